# scenarios/: scenario and suite files, SUMO networks and their loader. Sources arrive with the
# SUMO world issue; the target exists so that the dependency graph is fixed from the start.
add_library(wrft_scenarios INTERFACE)
target_link_libraries(wrft_scenarios INTERFACE wrft_core)
add_library(wrft::scenarios ALIAS wrft_scenarios)
