// WorldRFT modules. Shapes are commented as [B, ...]; ego frame is x forward, y left, m.
#include "model/networks.h"

#include <ATen/record_function.h>

#include <cmath>
#include <set>
#include <stdexcept>

namespace wrft::model {

namespace {
// A named range of the forward pass for LibTorch's profiler (bench/model_bench.cc's step
// breakdown: backward ops are attributed to the range of their forward op). Costs a branch when no
// profiler runs.
class ProfileRange {
 public:
  explicit ProfileRange(const char* name) : range_(at::RecordScope::USER_SCOPE) {
    if (range_.isActive()) range_.before(name);
  }
  void End() {
    if (range_.isActive()) range_.end();
  }

 private:
  at::RecordFunction range_;
};
}  // namespace


namespace F = torch::nn::functional;
using torch::indexing::Slice;

namespace {

int Ceil2(int x, int times) {
  for (int i = 0; i < times; ++i) x = (x + 1) / 2;
  return x;
}

torch::nn::Sequential Mlp(int in, int hidden, int out) {
  return torch::nn::Sequential(torch::nn::Linear(in, hidden), torch::nn::ReLU(),
                               torch::nn::Linear(hidden, out));
}

// A ResNet block: basic (two 3x3) or bottleneck (1x1, 3x3, 1x1 with expansion 4).
struct ResidualBlockImpl : torch::nn::Module {
  ResidualBlockImpl(int in, int planes, int stride, bool bottleneck) : bottleneck_(bottleneck) {
    const int out = bottleneck ? 4 * planes : planes;
    if (bottleneck) {
      conv1 = register_module(
          "conv1", torch::nn::Conv2d(torch::nn::Conv2dOptions(in, planes, 1).bias(false)));
      conv2 = register_module(
          "conv2",
          torch::nn::Conv2d(
              torch::nn::Conv2dOptions(planes, planes, 3).stride(stride).padding(1).bias(false)));
      conv3 = register_module(
          "conv3", torch::nn::Conv2d(torch::nn::Conv2dOptions(planes, out, 1).bias(false)));
      bn3 = register_module("bn3", torch::nn::BatchNorm2d(out));
    } else {
      conv1 = register_module(
          "conv1",
          torch::nn::Conv2d(
              torch::nn::Conv2dOptions(in, planes, 3).stride(stride).padding(1).bias(false)));
      conv2 = register_module(
          "conv2",
          torch::nn::Conv2d(torch::nn::Conv2dOptions(planes, planes, 3).padding(1).bias(false)));
    }
    bn1 = register_module("bn1", torch::nn::BatchNorm2d(planes));
    bn2 = register_module("bn2", torch::nn::BatchNorm2d(planes));
    if (stride != 1 || in != out) {
      downsample = register_module(
          "downsample",
          torch::nn::Sequential(
              torch::nn::Conv2d(torch::nn::Conv2dOptions(in, out, 1).stride(stride).bias(false)),
              torch::nn::BatchNorm2d(out)));
    }
    out_channels = out;
  }
  torch::Tensor forward(torch::Tensor x) {
    torch::Tensor y = torch::relu(bn1(conv1(x)));
    y = bn2(conv2(y));
    if (bottleneck_) y = bn3(conv3(torch::relu(y)));
    return torch::relu(y + (downsample ? downsample->forward(x) : x));
  }
  bool bottleneck_;
  int out_channels = 0;
  torch::nn::Conv2d conv1{nullptr}, conv2{nullptr}, conv3{nullptr};
  torch::nn::BatchNorm2d bn1{nullptr}, bn2{nullptr}, bn3{nullptr};
  torch::nn::Sequential downsample{nullptr};
};
TORCH_MODULE(ResidualBlock);

}  // namespace

ResNetImpl::ResNetImpl(int depth, double width_multiplier, int in_channels) {
  const std::vector<int> blocks =
      depth == 18 ? std::vector<int>{2, 2, 2, 2} : std::vector<int>{3, 4, 6, 3};
  const bool bottleneck = depth == 50;
  auto width = [&](int c) {
    return std::max(8, static_cast<int>(std::lround(c * width_multiplier)));
  };
  const int stem_channels = width(64);
  stem = register_module(
      "stem",
      torch::nn::Sequential(
          torch::nn::Conv2d(
              torch::nn::Conv2dOptions(in_channels, stem_channels, 7)
                  .stride(2)
                  .padding(3)
                  .bias(false)),
          torch::nn::BatchNorm2d(stem_channels), torch::nn::ReLU(),
          torch::nn::MaxPool2d(torch::nn::MaxPool2dOptions(3).stride(2).padding(1))));
  stages = torch::nn::Sequential();
  int in = stem_channels;
  const int planes[4] = {64, 128, 256, 512};
  for (int s = 0; s < 4; ++s) {
    for (int b = 0; b < blocks[s]; ++b) {
      ResidualBlock block(in, width(planes[s]), (b == 0 && s > 0) ? 2 : 1, bottleneck);
      in = block->out_channels;
      stages->push_back(block);
    }
    stage_channels.push_back(in);
    stage_ends.push_back(static_cast<int>(stages->size()));
  }
  register_module("stages", stages);
  out_channels = in;
}

torch::Tensor ResNetImpl::forward(torch::Tensor images) {
  return stages->forward(stem->forward(images));
}

std::vector<torch::Tensor> ResNetImpl::ForwardStages(torch::Tensor images) {
  std::vector<torch::Tensor> out;
  torch::Tensor x = stem->forward(images);
  size_t block = 0;
  for (int end : stage_ends) {
    for (; static_cast<int>(block) < end; ++block) x = stages->ptr(block)->as<ResidualBlockImpl>()->forward(x);
    out.push_back(x);
  }
  return out;
}

GeometryEncoderImpl::GeometryEncoderImpl(int dim) {
  auto block = [](int in, int out) {
    return torch::nn::Sequential(
        torch::nn::Conv2d(torch::nn::Conv2dOptions(in, out, 3).stride(2).padding(1)),
        torch::nn::ReLU());
  };
  body = register_module("body", torch::nn::ModuleList(block(3, 16), block(16, 32), block(32, 64),
                                                       block(64, dim), block(dim, dim)));
  depth_laterals = register_module("depth_laterals", torch::nn::ModuleList());
  for (int c : {32, 64, dim, dim}) {  // stages at strides 4, 8, 16, 32
    depth_laterals->push_back(torch::nn::Conv2d(torch::nn::Conv2dOptions(c, 16, 1)));
  }
  depth_head = register_module(
      "depth_head", torch::nn::Sequential(
                        torch::nn::Conv2d(torch::nn::Conv2dOptions(16, 16, 3).padding(1)),
                        torch::nn::ReLU(), torch::nn::Conv2d(torch::nn::Conv2dOptions(16, 1, 1))));
}

torch::Tensor GeometryEncoderImpl::Features(torch::Tensor images) {
  torch::Tensor x = images;
  for (const auto& stage : *body) x = stage->as<torch::nn::Sequential>()->forward(x);
  return x;
}

torch::Tensor GeometryEncoderImpl::forward(torch::Tensor images) {
  return Features(images).flatten(2).transpose(1, 2);  // [B, h * w, dim]
}

torch::Tensor GeometryEncoderImpl::PredictDepth(torch::Tensor images) {
  torch::Tensor x = images, sum;
  std::vector<int64_t> size4;
  for (int i = 0; i < 5; ++i) {
    x = body[i]->as<torch::nn::Sequential>()->forward(x);
    if (i == 0) continue;  // stride 2: below the prediction's resolution
    torch::Tensor lateral = depth_laterals[i - 1]->as<torch::nn::Conv2d>()->forward(x);
    if (i == 1) {
      size4 = {lateral.size(2), lateral.size(3)};
      sum = lateral;
    } else {
      sum = sum + F::interpolate(lateral, F::InterpolateFuncOptions()
                                              .size(size4)
                                              .mode(torch::kBilinear)
                                              .align_corners(false));
    }
  }
  return depth_head->forward(torch::relu(sum));
}

// [B, 5] raw (one-hot, m/s, m/s^2) -> the same with speed and acceleration scaled to about unit size.
torch::Tensor ScaledEgoStatus(const torch::Tensor& ego_status) {
  torch::Tensor scale = torch::tensor({1.0, 1.0, 1.0, 1.0 / kSpeedScaleMps, 1.0 / kAccelScaleMps2},
                                      ego_status.options());
  return ego_status * scale;
}

torch::Tensor LaplaceScale(const torch::Tensor& x) { return F::elu(x) + 1.0 + 1e-3; }

torch::Tensor PosesAlongPath(const torch::Tensor& path_xy, const torch::Tensor& arc_m) {
  torch::NoGradGuard no_grad;
  const int64_t B = path_xy.size(0), N = path_xy.size(1);
  const torch::Tensor vertices =
      torch::cat({torch::zeros({B, 1, 2}, path_xy.options()), path_xy.detach()}, 1);  // [B, N+1, 2]
  const torch::Tensor segment = vertices.narrow(1, 1, N) - vertices.narrow(1, 0, N);   // [B, N, 2]
  const torch::Tensor length = segment.norm(2, -1).clamp_min(1e-6);                   // [B, N]
  const torch::Tensor end_arc = length.cumsum(1);                                      // [B, N]
  // The segment a pose lies on: the first whose end is at or beyond its arc length; past the
  // path's end the last one, extended.
  const torch::Tensor index =
      torch::searchsorted(end_arc.contiguous(), arc_m.contiguous()).clamp_max(N - 1);  // [B, T]
  const torch::Tensor start_arc = end_arc.gather(1, index) - length.gather(1, index);
  const torch::Tensor fraction = (arc_m - start_arc) / length.gather(1, index);        // [B, T]
  const torch::Tensor index2 = index.unsqueeze(-1).expand({B, index.size(1), 2});
  const torch::Tensor start = vertices.narrow(1, 0, N).gather(1, index2);
  const torch::Tensor step = segment.gather(1, index2);
  const torch::Tensor xy = start + fraction.unsqueeze(-1) * step;
  const torch::Tensor yaw = torch::atan2(step.select(2, 1), step.select(2, 0)).unsqueeze(-1);
  return torch::cat({xy, yaw}, -1);
}

int64_t CountParameters(torch::nn::Module& module, bool trainable_only) {
  int64_t n = 0;
  for (const auto& p : module.parameters()) {
    if (!trainable_only || p.requires_grad()) n += p.numel();
  }
  return n;
}

Projection ProjectToCameras(const CameraLayout& layout, const torch::Tensor& points_ego) {
  const int C = static_cast<int>(layout.rig.cameras.size());
  std::vector<torch::Tensor> grids, valids, uvs;
  for (int c = 0; c < C; ++c) {
    const Camera& cam = layout.rig.cameras[c];
    // p_C = R^T (p_E - t): the rows of R^T are the columns of R (core's X_EC).
    const Rigid3 X_CE = cam.X_EC.Inverse();
    auto R = torch::tensor({X_CE.R(0, 0), X_CE.R(0, 1), X_CE.R(0, 2), X_CE.R(1, 0), X_CE.R(1, 1),
                            X_CE.R(1, 2), X_CE.R(2, 0), X_CE.R(2, 1), X_CE.R(2, 2)},
                           points_ego.options())
                 .view({3, 3});
    auto t = torch::tensor({X_CE.t.x, X_CE.t.y, X_CE.t.z}, points_ego.options());
    torch::Tensor p_C = torch::matmul(points_ego, R.t()) + t;  // [B, P, 3]
    torch::Tensor z = p_C.index({"...", 2});
    torch::Tensor z_safe = torch::where(z > 1e-3, z, torch::ones_like(z));
    torch::Tensor u = cam.K.fx_px * p_C.index({"...", 0}) / z_safe + cam.K.cx_px;
    torch::Tensor v = cam.K.fy_px * p_C.index({"...", 1}) / z_safe + cam.K.cy_px;
    torch::Tensor valid =
        (z > 1e-3) & (u >= 0) & (u < cam.width_px) & (v >= 0) & (v < cam.height_px);
    // Pixel centre at integer u in the view -> grid_sample's normalised coordinate.
    torch::Tensor gx = 2.0 * (u + layout.x0_px[c] + 0.5) / layout.view_width_px - 1.0;
    torch::Tensor gy = 2.0 * (v + layout.y0_px[c] + 0.5) / layout.view_height_px - 1.0;
    grids.push_back(torch::stack({gx, gy}, -1));
    valids.push_back(valid);
    uvs.push_back(torch::stack({u, v}, -1));
  }
  return {torch::stack(grids, 2), torch::stack(valids, 2), torch::stack(uvs, 2)};
}

WorldRftImpl::WorldRftImpl(const WorldRftConfig& cfg, const CameraLayout& lay)
    : config(cfg), layout(lay) {
  config.ValidateOrThrow();
  const int D = config.dim;
  const int C = static_cast<int>(layout.rig.cameras.size());
  feature_h = Ceil2(layout.view_height_px, 5);
  feature_w = Ceil2(layout.view_width_px, 5);
  const int tokens = layout.num_views * feature_h * feature_w;

  backbone = register_module("backbone", ResNet(config.resnet_depth, config.width_multiplier,
                                                 config.previous_frame_input ? 6 : 3));
  neck = register_module("neck",
                         torch::nn::Conv2d(torch::nn::Conv2dOptions(backbone->out_channels, D, 1)));
  local_neck = register_module(
      "local_neck", torch::nn::Conv2d(torch::nn::Conv2dOptions(backbone->stage_channels[1], D, 1)));
  local_h = Ceil2(layout.view_height_px, 3);
  local_w = Ceil2(layout.view_width_px, 3);
  position_embedding =
      register_parameter("position_embedding", 0.02 * torch::randn({1, tokens, D}));

  if (config.geometry_encoder == "builtin") {
    geometry = register_module("geometry", GeometryEncoder(config.geometry_dim));
  }
  if (config.geometry_encoder != "none") {
    geometry_projection =
        register_module("geometry_projection", torch::nn::Linear(config.geometry_dim, D));
    fusion = register_module("fusion", torch::nn::MultiheadAttention(
                                           torch::nn::MultiheadAttentionOptions(D, config.heads)));
    fusion_norm =
        register_module("fusion_norm", torch::nn::LayerNorm(torch::nn::LayerNormOptions({D})));
  }
  if (config.geometry_encoder != "builtin" && config.geometry_encoder != "none") {
    LoadTorchScriptGeometry(config.geometry_encoder);
  }
  if (config.latent_mode == "view_queries") {
    view_queries =
        register_parameter("view_queries", 0.02 * torch::randn({C * config.queries_per_view, D}));
    latent_attention = register_module(
        "latent_attention",
        torch::nn::MultiheadAttention(torch::nn::MultiheadAttentionOptions(D, config.heads)));
  }
  semantic_head = register_module(
      "semantic_head",
      torch::nn::Sequential(
          torch::nn::Conv2d(torch::nn::Conv2dOptions(D, D, 3).padding(1)), torch::nn::ReLU(),
          torch::nn::Conv2d(torch::nn::Conv2dOptions(D, config.num_semantic_classes, 1))));

  ego_embedding = register_module("ego_embedding", torch::nn::Linear(5, D));
  task_queries = register_parameter("task_queries", 0.02 * torch::randn({3, D}));
  task_cross = register_module(
      "task_cross",
      torch::nn::MultiheadAttention(torch::nn::MultiheadAttentionOptions(D, config.heads)));
  task_self = register_module(
      "task_self",
      torch::nn::MultiheadAttention(torch::nn::MultiheadAttentionOptions(D, config.heads)));
  task_norm1 =
      register_module("task_norm1", torch::nn::LayerNorm(torch::nn::LayerNormOptions({D})));
  task_norm2 =
      register_module("task_norm2", torch::nn::LayerNorm(torch::nn::LayerNormOptions({D})));
  const int N = config.path_points, T = config.traj_points;
  target_head = register_module("target_head", Mlp(D, D, 4));
  path_head = register_module("path_head", Mlp(D, D, N * 2));
  traj_head = register_module("traj_head", Mlp(D, D, T * 3));
  variance_head = register_module("variance_head", Mlp(D, D, T * 2));

  state_mlp = register_module("state_mlp", torch::nn::ModuleList());
  offset_mlp = register_module("offset_mlp", torch::nn::ModuleList());
  uncertainty_mlp = register_module("uncertainty_mlp", torch::nn::ModuleList());
  fusion_mlp = register_module("fusion_mlp", torch::nn::ModuleList());
  delta_mlp = register_module("delta_mlp", torch::nn::ModuleList());
  const int state_in = 2 + 2 + N * 2 + T * 3;
  const int out_size[3] = {2, N * 2, T * 3};
  for (int t = 0; t < 3; ++t) {
    state_mlp->push_back(Mlp(state_in, D, D));
    offset_mlp->push_back(Mlp(2 * D + 2, D, config.sampling_offsets * 2));  // per point
    uncertainty_mlp->push_back(Mlp(2, D, D));
    fusion_mlp->push_back(Mlp(4 * D, D, D));
    delta_mlp->push_back(Mlp(D, D, out_size[t]));
  }
  if (config.use_world_model) {
    world_input = register_module("world_input", Mlp(D + T * 3, D, D));
    world_decoder = register_module(
        "world_decoder", torch::nn::TransformerEncoder(torch::nn::TransformerEncoderOptions(
                             torch::nn::TransformerEncoderLayerOptions(D, config.heads)
                                 .dim_feedforward(2 * D)
                                 .dropout(0.0),
                             config.world_decoder_layers)));
  }
  // Registered last, so that models without it draw the same initial weights as before it existed.
  if (config.lead_head) lead_head = register_module("lead_head", Mlp(D, D, 3));
}

void WorldRftImpl::FreezeGeometry() {
  if (!geometry) return;
  for (auto& p : geometry->parameters()) p.set_requires_grad(false);
  geometry->eval();
}

void WorldRftImpl::LoadTorchScriptGeometry(const std::string& path) {
  try {
    geometry_script = torch::jit::load(path);
  } catch (const c10::Error& e) {
    throw std::runtime_error("geometry encoder '" + path +
                             "': cannot load TorchScript: " + e.what_without_backtrace());
  }
  geometry_script.eval();
  for (auto p : geometry_script.parameters()) p.set_requires_grad(false);
  has_geometry_script = true;
}

torch::Tensor WorldRftImpl::Encode(torch::Tensor images, torch::Tensor* local_maps,
                                   torch::Tensor* semantic_logits) {
  const int64_t channels = config.previous_frame_input ? 6 : 3;
  if (images.dim() != 5 || images.size(2) != channels) {
    throw std::invalid_argument(
        "WorldRft: images need " + std::to_string(channels) + " channels per view" +
        (config.previous_frame_input ? " (previous_frame_input: build them with ModelImages)"
                                     : "") +
        ", got " +
        (images.dim() == 5 ? std::to_string(images.size(2)) + " channels"
                           : "a " + std::to_string(images.dim()) + "-D tensor, not [B, V, C, H, W]"));
  }
  const int64_t B = images.size(0), V = images.size(1);
  torch::Tensor flat = images.flatten(0, 1);  // [B * V, 3 or 6, H, W]
  ProfileRange backbone_range("wrft::backbone");
  const std::vector<torch::Tensor> stages = backbone->ForwardStages(flat);
  flat = flat.narrow(1, 0, 3);  // the current frame: what the geometry prior reads
  torch::Tensor fmap = neck->forward(stages.back());  // [B * V, D, h, w]
  const int64_t D = fmap.size(1), h = fmap.size(2), w = fmap.size(3);
  if (h != feature_h || w != feature_w) {
    throw std::invalid_argument("WorldRft: images of " + std::to_string(images.size(3)) + " x " +
                                std::to_string(images.size(4)) + " do not match the layout's " +
                                std::to_string(layout.view_height_px) + " x " +
                                std::to_string(layout.view_width_px));
  }
  if (local_maps) {
    torch::Tensor local = local_neck->forward(stages[1]);  // [B * V, D, H / 8, W / 8]
    *local_maps = local.view({B, V, D, local.size(2), local.size(3)});
  }
  torch::Tensor tokens =
      fmap.flatten(2).transpose(1, 2).reshape({B, V * h * w, D}) + position_embedding;
  backbone_range.End();
  if (config.geometry_encoder != "none") {
    ProfileRange geometry_range("wrft::geometry_and_fusion");
    torch::Tensor geo;
    if (has_geometry_script) {
      torch::NoGradGuard no_grad;
      geo = geometry_script.forward({flat}).toTensor();  // [B * V, N3, geometry_dim]
    } else {
      geo = geometry->forward(flat);  // frozen: no gradient reaches it
    }
    geo = geometry_projection->forward(geo.reshape({B, -1, geo.size(-1)}));  // [B, N3, D]
    auto [attn, weights] =
        fusion->forward(tokens.transpose(0, 1), geo.transpose(0, 1), geo.transpose(0, 1));
    tokens = fusion_norm->forward(tokens + attn.transpose(0, 1));
  }
  if (semantic_logits) {
    ProfileRange semantic_range("wrft::semantic_head");
    // L_sem is decoded from the fused tokens (so it shapes the latent), at 1/4 resolution.
    torch::Tensor grid = tokens.view({B, V, h, w, D}).permute({0, 1, 4, 2, 3}).reshape({B * V, D, h, w});
    *semantic_logits = F::interpolate(
        semantic_head->forward(grid),
        F::InterpolateFuncOptions()
            .size(std::vector<int64_t>{(images.size(3) + 3) / 4, (images.size(4) + 3) / 4})
            .mode(torch::kBilinear)
            .align_corners(false));
  }
  if (config.latent_mode == "all_tokens") return tokens;
  ProfileRange latent_range("wrft::latent_attention");
  // LAW-style: each camera's queries attend only to that camera's tokens.
  const int C = static_cast<int>(layout.rig.cameras.size()), q = config.queries_per_view;
  torch::Tensor mask = torch::full({C * q, V * h * w}, -1e9, tokens.options());
  for (int c = 0; c < C; ++c) {
    const int v = layout.view_of_camera[c];
    const double scale = static_cast<double>(w) / layout.view_width_px;
    const int col0 = static_cast<int>(std::floor(layout.x0_px[c] * scale));
    const int col1 = std::max(
        col0 + 1,
        static_cast<int>(std::ceil((layout.x0_px[c] + layout.rig.cameras[c].width_px) * scale)));
    for (int r = 0; r < h; ++r) {
      mask.index_put_({Slice(c * q, (c + 1) * q),
                       Slice(v * h * w + r * w + col0, v * h * w + r * w + std::min<int>(col1, w))},
                      0.0);
    }
  }
  torch::Tensor queries = view_queries.unsqueeze(1).expand({C * q, B, D});
  auto [latent, weights] = latent_attention->forward(queries, tokens.transpose(0, 1),
                                                     tokens.transpose(0, 1), {}, false, mask);
  return latent.transpose(0, 1);  // [B, C * q, D]
}

torch::Tensor WorldRftImpl::EncodeLatent(torch::Tensor images) {
  return Encode(images, nullptr, nullptr);
}

torch::Tensor WorldRftImpl::SampleOffsets(int task, const torch::Tensor& points_ego,
                                          const torch::Tensor& query, const torch::Tensor& state) {
  const int64_t B = points_ego.size(0), P = points_ego.size(1), S = config.sampling_offsets;
  // Learned offsets in feature-map pixels, one set per point (from the task query, the state
  // and the point itself).
  torch::Tensor per_point_in =
      torch::cat({query.unsqueeze(1).expand({B, P, query.size(-1)}),
                  state.unsqueeze(1).expand({B, P, state.size(-1)}),
                  points_ego.narrow(-1, 0, 2) / kPositionScaleM},
                 -1);
  return offset_mlp[task]->as<torch::nn::Sequential>()->forward(per_point_in).view({B, P, S, 2});
}

LocalSamples WorldRftImpl::SampleLocal(const torch::Tensor& points_ego,
                                       const torch::Tensor& offsets_px,
                                       const torch::Tensor& local_maps) {
  const int64_t B = points_ego.size(0), P = points_ego.size(1);
  const int C = static_cast<int>(layout.rig.cameras.size());
  Projection proj;
  {
    // Where to look is a function of the plan, not a path for its gradient.
    torch::NoGradGuard no_grad;
    proj = ProjectToCameras(layout, points_ego);
  }
  torch::Tensor scale = torch::tensor({2.0 / local_w, 2.0 / local_h}, points_ego.options());
  const torch::Tensor offsets = offsets_px * scale;
  // One grid_sample per view for all the cameras it holds (NAVSIM's three cameras share the one
  // stitched view) and all the points of every task: every sampled location is computed
  // independently, so this equals one call per camera and task, bit for bit.
  std::vector<torch::Tensor> per_camera(C);  // [B, P, D]
  for (int v = 0; v < static_cast<int>(local_maps.size(1)); ++v) {
    std::vector<int> cams;
    std::vector<torch::Tensor> grids;
    for (int c = 0; c < C; ++c) {
      if (layout.view_of_camera[c] != v) continue;
      cams.push_back(c);
      grids.push_back(proj.grid.select(2, c).unsqueeze(2) + offsets);  // [B, P, S, 2]
    }
    if (cams.empty()) continue;
    torch::Tensor sampled = F::grid_sample(local_maps.select(1, v), torch::cat(grids, 1),
                                           F::GridSampleFuncOptions()
                                               .mode(torch::kBilinear)
                                               .padding_mode(torch::kZeros)
                                               .align_corners(false));  // [B, D, cams * P, S]
    const torch::Tensor per_point = sampled.mean(-1).transpose(1, 2);  // [B, cams * P, D]
    for (size_t i = 0; i < cams.size(); ++i)
      per_camera[cams[i]] = per_point.narrow(1, static_cast<int64_t>(i) * P, P);
  }
  torch::Tensor sum = torch::zeros({B, P, config.dim}, points_ego.options());
  torch::Tensor count = torch::zeros({B, P, 1}, points_ego.options());
  for (int c = 0; c < C; ++c) {
    torch::Tensor valid = proj.valid.select(2, c).unsqueeze(-1).to(points_ego.dtype());
    sum = sum + per_camera[c] * valid;
    count = count + valid;
  }
  // Mean over the cameras that see a point.
  return {sum / count.clamp_min(1.0), (count > 0).to(points_ego.dtype())};
}

static torch::Tensor MeanOverValidPoints(const LocalSamples& samples, int64_t first, int64_t count) {
  // Mean over the points that some camera sees; a plan no camera sees (e.g. standing still)
  // gives zeros.
  const torch::Tensor per_point = samples.per_point.narrow(1, first, count).contiguous();
  const torch::Tensor valid = samples.point_valid.narrow(1, first, count).contiguous();
  return (per_point * valid).sum(1) / valid.sum(1).clamp_min(1.0);  // [B, D]
}

EncodedScene WorldRftImpl::EncodeScene(const torch::Tensor& images, bool semantic) {
  EncodedScene scene;
  scene.latent =
      Encode(images, &scene.local_maps, semantic ? &scene.semantic_logits : nullptr);
  return scene;
}

std::vector<torch::Tensor> WorldRftImpl::EncoderParameters() {
  // Top-level names of the perception half's modules and parameters.
  static const std::set<std::string> kEncoder = {
      "backbone", "neck", "local_neck", "position_embedding", "geometry", "geometry_projection",
      "fusion", "fusion_norm", "view_queries", "latent_attention", "semantic_head"};
  std::vector<torch::Tensor> out;
  for (const auto& item : named_parameters()) {
    const std::string head = item.key().substr(0, item.key().find('.'));
    if (kEncoder.count(head)) out.push_back(item.value());
  }
  return out;
}

torch::Tensor ModelImages(const WorldRftConfig& config, const torch::Tensor& current,
                          const torch::Tensor& previous) {
  if (!config.previous_frame_input) return current;
  return StackPreviousFrame(current, previous.defined() ? previous : current);
}

torch::Tensor StackPreviousFrame(const torch::Tensor& current, const torch::Tensor& previous) {
  return torch::cat({current, current - previous}, 2);
}

PlanOutputs WorldRftImpl::forward(const PlanInputs& in, ForwardParts parts) {
  return PlanFromScene(EncodeScene(in.images, parts.semantic), in.ego_status, parts);
}

PlanOutputs WorldRftImpl::PlanFromScene(const EncodedScene& scene,
                                        const torch::Tensor& ego_status, ForwardParts parts) {
  PlanOutputs out;
  out.latent = scene.latent;
  out.semantic_logits = scene.semantic_logits;
  const torch::Tensor& local_maps = scene.local_maps;
  const int64_t B = ego_status.size(0);
  const int N = config.path_points, T = config.traj_points, D = config.dim;

  ProfileRange planner_range("wrft::planner_heads");
  torch::Tensor ego_in = ScaledEgoStatus(ego_status);
  if (!config.ego_acceleration_input || !config.ego_speed_input) {
    ego_in = ego_in * torch::tensor({1.0, 1.0, 1.0, config.ego_speed_input ? 1.0 : 0.0,
                                     config.ego_acceleration_input ? 1.0 : 0.0},
                                    ego_in.options());
  }
  torch::Tensor q = task_queries.unsqueeze(0).expand({B, 3, D}) +
                    ego_embedding->forward(ego_in).unsqueeze(1);
  auto [cross, w1] = task_cross->forward(q.transpose(0, 1), out.latent.transpose(0, 1),
                                         out.latent.transpose(0, 1));
  q = task_norm1->forward(q + cross.transpose(0, 1));
  auto [self, w2] = task_self->forward(q.transpose(0, 1), q.transpose(0, 1), q.transpose(0, 1));
  q = task_norm2->forward(q + self.transpose(0, 1));  // [B, 3, D]: target, path, trajectory

  // The heads predict residuals over a kinematic prior: constant speed straight ahead (or along
  // the predicted path, trajectory_prior: path) for the trajectory and target, a straight path at
  // path_spacing_m. It puts the first projections in front of the cameras, so local features (and
  // their gradients) exist from the first step.
  const torch::Tensor speed = ego_status.select(1, 3).unsqueeze(1);  // [B, 1] m/s
  const torch::Tensor times =
      torch::arange(1, T + 1, ego_status.options()) * config.traj_interval_s;
  torch::Tensor path_prior = torch::zeros({B, N, 2}, ego_status.options());
  path_prior.select(2, 0).copy_((torch::arange(1, N + 1, ego_status.options()) * config.path_spacing_m)
                                    .unsqueeze(0)
                                    .expand({B, N}));
  // Residuals in units of kResidualScaleM (yaw in rad), so that unit-size outputs of the heads
  // reach the metres a plan departs from the prior by.
  torch::Tensor path =
      path_prior + kResidualScaleM * path_head->forward(q.select(1, 1)).view({B, N, 2});
  if (!config.use_path) path = torch::zeros_like(path);
  const torch::Tensor arc_m = speed.clamp_min(0.0) * times.unsqueeze(0);  // [B, T]
  torch::Tensor traj_prior;
  if (config.trajectory_prior == "path") {
    traj_prior = PosesAlongPath(path, arc_m);
  } else {
    traj_prior = torch::zeros({B, T, 3}, ego_status.options());
    traj_prior.select(2, 0).copy_(speed * times.unsqueeze(0));
  }
  torch::Tensor target_prior = traj_prior.select(1, T - 1).narrow(-1, 0, 2);

  const torch::Tensor pose_scale =
      torch::tensor({kResidualScaleM, kResidualScaleM, 1.0}, ego_status.options());
  torch::Tensor target_raw = target_head->forward(q.select(1, 0));
  torch::Tensor mu = target_prior + kResidualScaleM * target_raw.index({Slice(), Slice(0, 2)});
  torch::Tensor b = LaplaceScale(target_raw.index({Slice(), Slice(2, 4)}));
  if (!config.use_target) {
    mu = torch::zeros_like(mu);
    b = torch::ones_like(b);
  }
  torch::Tensor traj = traj_prior + traj_head->forward(q.select(1, 2)).view({B, T, 3}) * pose_scale;
  if (config.lead_head) out.lead = lead_head->forward(q.select(1, 2));
  out.target_iterations.push_back(mu);
  out.path_iterations.push_back(path);
  out.traj_iterations.push_back(traj);

  planner_range.End();
  ProfileRange refinement_range("wrft::refinement");
  const double alpha = config.refinement_alpha;
  for (int k = 0; k < config.refinement_iterations; ++k) {
    torch::Tensor state_in =
        torch::cat({mu, b, path.flatten(1), traj.flatten(1)}, -1) / kPositionScaleM;
    // The tasks of one iteration read the same plan, so their points are sampled in one pass.
    std::vector<int> tasks;
    std::vector<torch::Tensor> states, points, offsets;
    std::vector<int64_t> first_point;
    int64_t points_so_far = 0;
    for (int task = 0; task < 3; ++task) {
      if ((task == 0 && !config.use_target) || (task == 1 && !config.use_path)) continue;
      torch::Tensor state = state_mlp[task]->as<torch::nn::Sequential>()->forward(state_in);
      torch::Tensor xy = task == 0   ? mu.unsqueeze(1)
                         : task == 1 ? path
                                     : traj.index({"...", Slice(0, 2)});
      // Projections are detached: where to look is not a path for the plan's gradient.
      torch::Tensor p =
          torch::cat({xy, torch::zeros_like(xy.index({"...", Slice(0, 1)}))}, -1).detach();
      tasks.push_back(task);
      states.push_back(state);
      offsets.push_back(SampleOffsets(task, p, q.select(1, task), state));
      first_point.push_back(points_so_far);
      points_so_far += p.size(1);
      points.push_back(p);
    }
    const LocalSamples samples =
        SampleLocal(torch::cat(points, 1), torch::cat(offsets, 1), local_maps);
    torch::Tensor new_mu = mu, new_path = path, new_traj = traj;
    for (size_t i = 0; i < tasks.size(); ++i) {
      const int task = tasks[i];
      const torch::Tensor& state = states[i];
      torch::Tensor local = MeanOverValidPoints(samples, first_point[i], points[i].size(1));
      torch::Tensor f_b =
          uncertainty_mlp[task]->as<torch::nn::Sequential>()->forward(b / kPositionScaleM);
      torch::Tensor fused = fusion_mlp[task]->as<torch::nn::Sequential>()->forward(
          torch::cat({local, q.select(1, task), state, f_b}, -1));
      torch::Tensor delta = delta_mlp[task]->as<torch::nn::Sequential>()->forward(fused);
      if (task == 0) new_mu = mu + alpha * kResidualScaleM * delta;
      if (task == 1) new_path = path + alpha * kResidualScaleM * delta.view({B, N, 2});
      if (task == 2) new_traj = traj + alpha * delta.view({B, T, 3}) * pose_scale;
    }
    mu = new_mu;
    path = new_path;
    traj = new_traj;
    out.target_iterations.push_back(mu);
    out.path_iterations.push_back(path);
    out.traj_iterations.push_back(traj);
  }
  refinement_range.End();
  out.target_mu = mu;
  out.target_b = b;
  out.path = path;
  out.traj = traj;
  out.traj_log_std = config.log_std_min +
                     (config.log_std_max - config.log_std_min) *
                         torch::sigmoid(variance_head->forward(q.select(1, 2)).view({B, T, 2}));
  if (config.use_world_model && parts.world_model) {
    ProfileRange world_range("wrft::world_decoder");
    torch::Tensor plan =
        (traj.flatten(1) / kPositionScaleM).unsqueeze(1).expand({B, out.latent.size(1), T * 3});
    torch::Tensor x = world_input->forward(torch::cat({out.latent, plan}, -1));
    out.next_latent = world_decoder->forward(x.transpose(0, 1)).transpose(0, 1);
  }
  return out;
}

}  // namespace wrft::model
