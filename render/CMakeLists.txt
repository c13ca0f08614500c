# render/: offscreen OpenGL (OSMesa by default) renderer of surround-view frames.
add_library(wrft_render gl_context_osmesa.cc gl_probe.cc)
target_link_libraries(wrft_render PUBLIC wrft_core PRIVATE PkgConfig::OSMESA)
add_library(wrft::render ALIAS wrft_render)
