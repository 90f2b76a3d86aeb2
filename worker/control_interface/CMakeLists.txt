# shepherd_control_interface (header-only): what a controller sees and sets (robot_io.h, the
# RM 3.3 readings and the wheels, LEDs) and the 2-D vectors it computes with (geometry.h). The
# simulator calls controllers through it and the controllers implement it; neither Box2D nor
# any other library is behind it.
add_library(shepherd_control_interface INTERFACE)
target_include_directories(shepherd_control_interface INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
