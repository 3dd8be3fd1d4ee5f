doodle_plugin(jumps jumps.cpp)
