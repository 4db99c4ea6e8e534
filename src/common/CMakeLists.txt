add_library(bodynav_common STATIC src/config_reader.cpp)
target_include_directories(bodynav_common PUBLIC include)
target_link_libraries(bodynav_common PRIVATE yaml-cpp)
