doodle_plugin(locomotion locomotion.cpp)
