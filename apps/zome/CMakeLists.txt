file(GLOB _cli_src CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp")
add_executable(zome ${_cli_src})
target_link_libraries(zome PRIVATE libzome)
