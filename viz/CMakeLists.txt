# Headless frame rendering (`pdamp render`) and line plots (frf, ringdown): VTK off-screen under X (Xvfb when there is no display).
# Only this library sees VTK's rendering modules; its public header has no VTK in it.
file(GLOB viz_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(pdamp_viz STATIC ${viz_sources})
# Its include root links viz/ alone (src/CMakeLists.txt explains why).
set(viz_root ${PROJECT_BINARY_DIR}/include_roots/viz)
file(MAKE_DIRECTORY ${viz_root})
file(CREATE_LINK ${CMAKE_CURRENT_SOURCE_DIR} ${viz_root}/viz SYMBOLIC)
target_include_directories(pdamp_viz PUBLIC ${viz_root})
target_link_libraries(pdamp_viz PUBLIC pdamp_core
  PRIVATE pdamp_warnings X11::X11
          VTK::CommonCore VTK::CommonDataModel VTK::IOXML VTK::IOXMLParser VTK::IOImage
          VTK::FiltersCore VTK::RenderingCore VTK::RenderingOpenGL2 VTK::RenderingAnnotation
          VTK::RenderingFreeType VTK::ChartsCore VTK::ViewsContext2D VTK::RenderingContext2D
          VTK::RenderingContextOpenGL2)
# Registers the OpenGL and FreeType factory overrides; without it a render window is abstract and
# crashes (environment.md).
vtk_module_autoinit(TARGETS pdamp_viz MODULES VTK::RenderingCore VTK::RenderingOpenGL2
                    VTK::RenderingFreeType VTK::RenderingAnnotation VTK::RenderingContextOpenGL2)
