doodle_plugin(flips flips.cpp)
