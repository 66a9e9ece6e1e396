# Offline tools: run by developers, never by the programs students use.
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/make_human/CMakeLists.txt) # TEMP until the generator lands
  add_subdirectory(make_human)
endif()
