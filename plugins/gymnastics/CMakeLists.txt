doodle_plugin(gymnastics gymnastics.cpp)
