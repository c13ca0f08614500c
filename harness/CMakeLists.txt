# harness/: what orchestrates, one folder (and library) per stage. Dependencies run one way:
# cli -> {eval, train} -> sim, and train -> eval; never back. Only sim/ touches libsumo.
add_subdirectory(sim)
add_subdirectory(eval)
add_subdirectory(train)
add_subdirectory(cli)

# Everything of harness/ in one target, for tests and benchmarks that exercise several stages.
add_library(wrft_harness INTERFACE)
target_link_libraries(wrft_harness INTERFACE wrft_harness_cli wrft_harness_train wrft_harness_eval
                      wrft_harness_sim)
add_library(wrft::harness ALIAS wrft_harness)
