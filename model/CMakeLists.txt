# model/: WorldRFT in LibTorch. The only module (with harness training sources) that sees torch.
add_library(wrft_model camera_layout.cc checkpoint.cc config.cc grpo.cc losses.cc networks.cc
            torch_probe.cc torchscript_policy.cc worldrft_policy.cc)
target_link_libraries(wrft_model PUBLIC wrft_core ${TORCH_LIBRARIES} PRIVATE yaml-cpp ${CMAKE_DL_LIBS})
target_compile_definitions(wrft_model PRIVATE WRFT_MODEL_CONFIGS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/configs")
add_library(wrft::model ALIAS wrft_model)
