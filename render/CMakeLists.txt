# render/: offscreen OpenGL (OSMesa by default) renderer of surround-view frames.
add_library(wrft_render gl_context_osmesa.cc gl_probe.cc gl_renderer.cc render_scene.cc rig.cc
            triangulate.cc)
target_link_libraries(wrft_render PUBLIC wrft_core PRIVATE PkgConfig::OSMESA yaml-cpp)
target_compile_definitions(wrft_render PRIVATE WRFT_RIGS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/rigs")
add_library(wrft::render ALIAS wrft_render)
