# harness/sim/: everything that talks to SUMO (World, SumoClient over libsumo or libtraci, map
# extraction, agent futures and forks, route follower, the sumo-gui viewer, SUMO's doctor probe).
add_library(wrft_harness_sim agent_futures.cc curve_speed.cc route_follower.cc sumo_home.cc sumo_map.cc
            sumo_gui_viewer.cc sumo_client_embedded.cc sumo_client_remote.cc sumo_probe.cc
            world.cc)
target_compile_definitions(wrft_harness_sim PRIVATE WRFT_SUMO_HOME="${WRFT_SUMO_HOME}")
target_link_libraries(wrft_harness_sim PUBLIC wrft_core wrft_scoring wrft_scenarios
                      PRIVATE wrft::sumo wrft::traci)
