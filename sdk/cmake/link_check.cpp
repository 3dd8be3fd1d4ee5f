// The body of the stage graph's link checks (sdk/CMakeLists.txt, doodle_stage): nothing runs; the
// check is that the link of one whole stage with only the stages it depends on succeeds.
int main() { return 0; }
