doodle_plugin(example example.cpp)
