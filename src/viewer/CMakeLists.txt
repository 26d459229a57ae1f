# The viewer's data (DESIGN.md `viewer`): what a page embeds, made from the library's models.
# The page's scripts are viewer/web (npm), bundled at build time (the top-level CMakeLists).
find_package(Boost 1.74 REQUIRED)  # headers only: base64 (Boost.Archive iterators)
stratagem_module(viewer
  SOURCES execution_record.cpp page.cpp view_data.cpp
  PUBLIC_DEPS stratagem::validation stratagem::strategy stratagem::robot nlohmann_json::nlohmann_json
  PRIVATE_DEPS Boost::headers)
