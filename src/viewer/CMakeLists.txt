# The replay page's HTML (with its script and style) compiled into the
# library as one string, so the binary writes pages without any other file.
set(ka_page_cc "${CMAKE_CURRENT_BINARY_DIR}/generated/page_html.cc")
add_custom_command(
  OUTPUT "${ka_page_cc}"
  COMMAND "${CMAKE_COMMAND}" -DIN=${CMAKE_CURRENT_SOURCE_DIR}/page.html -DOUT=${ka_page_cc} -P
          "${PROJECT_SOURCE_DIR}/cmake/embed_text.cmake"
  DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/page.html" "${PROJECT_SOURCE_DIR}/cmake/embed_text.cmake"
  COMMENT "embedding the replay page")
ka_module(viewer DEPS simspark core)
target_sources(ka_viewer PRIVATE "${ka_page_cc}")
