doodle_plugin(mechbot mechbot.cpp)
