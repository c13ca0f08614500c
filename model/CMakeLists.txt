# model/: WorldRFT in LibTorch. The only module (with harness training sources) that sees torch.
add_library(wrft_model torch_probe.cc)
target_link_libraries(wrft_model PUBLIC wrft_core PRIVATE ${TORCH_LIBRARIES})
target_include_directories(wrft_model SYSTEM PRIVATE ${TORCH_INCLUDE_DIRS})
add_library(wrft::model ALIAS wrft_model)
