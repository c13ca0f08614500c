"""Example: export a planner for `wrft run --policy torchscript:planner.pt` (see
docs/torchscript-policy.md for the tensor contract). Replace Planner with your model."""
import torch


class Planner(torch.nn.Module):
    def forward(self, images: torch.Tensor, ego_status: torch.Tensor) -> torch.Tensor:
        # images: [1, V, 3, H, W] float32 in [0, 1]; ego_status: [1, 5]
        t = torch.arange(1, 9, dtype=torch.float32) * 0.5
        x = t * ego_status[0, 3]
        z = torch.zeros(8)
        return torch.stack([x, z, z], 1).unsqueeze(0)  # [1, 8, 3] (x, y, yaw), ego frame


if __name__ == "__main__":
    torch.jit.script(Planner()).save("planner.pt")
