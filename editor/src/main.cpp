// Entry point of `doodle`: dispatches to the subcommand named by the first argument; with no
// argument it opens the editor (or, with no display, says how to render headless).
#include <doodle/plugin_calls.hpp>

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <iostream>
#include <new>
#include <streambuf>
#include <string>

#include "cli/command.hpp"

namespace {

using namespace doodle::cli;

void print_help() {
  std::cout << "doodle " DOODLE_VERSION " - sketch a character, doodle its motion, watch it move\n\n"
            << "usage: doodle <command> [options]\n\ncommands:\n";
  for (const auto& [name, command] : command_registry()) {
    std::string usage = "  " + command.usage;
    if (usage.size() < 44)
      usage.resize(44, ' ');
    else
      usage += "\n" + std::string(44, ' ');
    std::cout << usage << command.summary << "\n";
  }
  std::cout << "\n  --help, -h                                this text\n"
            << "  --version                                 the version\n"
            << "  --allow-plugins                           load plugins from outside doodle's own folder that\n"
            << "                                            nobody approved yet (a plugin is a program)\n"
            << "\nExit status: 0 success, 1 bad input or failed inference, 2 usage error.\n";
}

// Splits argv into positionals and options; options listed in value_options take the next
// argument (or "--opt=value"). Returns false with a message on a malformed line.
bool parse_args(const Command& command, int argc, char** argv, Args& args, std::string& problem) {
  for (int i = 2; i < argc; ++i) {
    std::string arg = argv[i];
    if (arg.size() > 1 && arg[0] == '-' && arg != "-") {
      std::string value;
      bool has_value = false;
      if (auto eq = arg.find('='); eq != std::string::npos && arg.rfind("--", 0) == 0) {
        value = arg.substr(eq + 1);
        arg = arg.substr(0, eq);
        has_value = true;
      }
      bool takes_value = false, is_switch = false;
      for (const auto& name : command.value_options) takes_value |= (name == arg);
      for (const auto& name : command.switches) is_switch |= (name == arg);
      for (const auto& name : common_switches()) is_switch |= (name == arg);
      if (!takes_value && !is_switch) {
        problem = "unknown option " + arg;
        return false;
      }
      if (is_switch && has_value) {
        problem = "option " + arg + " takes no value";
        return false;
      }
      if (takes_value && !has_value) {
        if (i + 1 >= argc) {
          problem = "option " + arg + " needs a value";
          return false;
        }
        value = argv[++i];
      }
      args.options[arg] = value;
    } else {
      args.positional.push_back(arg);
    }
  }
  return true;
}

// stdout as doodle writes it: buffered writes to descriptor 1 that keep why output was lost, so
// that the error can say it ("No space left on device"; stdio forgets once its buffer is dropped).
// A stdout that was closed (`doodle ... >&-`) loses everything written to it.
class StdoutBuffer : public std::streambuf {
 public:
  explicit StdoutBuffer(bool closed) : closed_(closed), error_(closed ? EBADF : 0) {
    setp(buffer_, buffer_ + sizeof buffer_);
  }
  bool lost() const { return lost_; }
  std::string why() const { return closed_ ? "stdout is closed" : std::strerror(error_); }

 protected:
  int_type overflow(int_type c) override {
    if (sync() != 0) return traits_type::eof();
    if (!traits_type::eq_int_type(c, traits_type::eof())) {
      *pptr() = traits_type::to_char_type(c);
      pbump(1);
    }
    return traits_type::not_eof(c);
  }
  int sync() override {
    const char* data = pbase();
    size_t left = size_t(pptr() - pbase());
    while (left > 0 && error_ == 0) {
      ssize_t n = ::write(STDOUT_FILENO, data, left);
      if (n < 0 && errno == EINTR) continue;
      if (n <= 0)
        error_ = n < 0 ? errno : EIO;
      else
        data += n, left -= size_t(n);
    }
    lost_ |= left > 0;
    setp(buffer_, buffer_ + sizeof buffer_);
    return lost_ ? -1 : 0;
  }

 private:
  bool closed_, lost_ = false;
  int error_;
  char buffer_[1 << 16];
};

// Puts /dev/null on whichever of stdin, stdout and stderr is closed, so that no file doodle opens
// (a sketch being saved, a render's temporary) takes descriptor 1 and receives the output. True
// when stdout was closed.
bool hold_standard_descriptors() {
  bool stdout_closed = false;
  for (int fd = 0; fd <= 2; ++fd) {
    if (::fcntl(fd, F_GETFD) != -1 || errno != EBADF) continue;
    int held = ::open("/dev/null", fd == 0 ? O_RDONLY : O_WRONLY);
    if (held >= 0 && held != fd) {
      ::dup2(held, fd);
      ::close(held);
    }
    stdout_closed |= fd == 1;
  }
  return stdout_closed;
}

// What a command printed must have reached stdout: a write that failed (a full disk, a closed
// stdout) turns a success into exit 1, said on stderr, instead of an empty output and exit 0.
int finish_output(int status, const StdoutBuffer& output) {
  std::cout.flush();
  if (!output.lost() || status != kExitOk) return status;  // a failed command has said what went wrong
  print_diagnostic("error: cannot write the output: " + output.why());
  return kExitBadInput;
}

// The command named by argv[1], run with its arguments parsed into `args`.
int dispatch(int argc, char** argv, Args& args) {
  std::string name = argc > 1 ? argv[1] : "edit";
  if (name == "--help" || name == "-h" || name == "help") {
    print_help();
    return kExitOk;
  }
  if (name == "--version") {
    std::cout << "doodle " DOODLE_VERSION "\n";
    return kExitOk;
  }
  auto& registry = command_registry();
  auto it = registry.find(name);
  if (it == registry.end()) {
    if (name == "edit") {
      std::cerr << "doodle: the editor is not built yet; try 'doodle --help'\n";
      return kExitUsage;
    }
    return report_usage("", "unknown command '" + name + "'");
  }
  std::string problem;
  if (!parse_args(it->second, argc, argv, args, problem)) return report_usage(name, problem);
  if (args.has("--help") || args.has("-h")) {
    std::cout << "usage: doodle " << it->second.usage << "\n" << it->second.summary << "\n";
    return kExitOk;
  }
  return it->second.run(args);
}

// A rainy-day reserve: the first allocation that fails frees it and throws std::bad_alloc, so
// what unwinds has memory to unwind with (nlohmann's destructors allocate as they free: without
// it, a bake that ran out of memory aborted in a destructor, now and then, instead of saying so).
constexpr size_t kOutOfMemoryReserve = size_t(16) << 20;
char* out_of_memory_reserve = nullptr;

void on_out_of_memory() {
  delete[] out_of_memory_reserve;
  out_of_memory_reserve = nullptr;
  throw std::bad_alloc();
}

}  // namespace

int main(int argc, char** argv) {
  out_of_memory_reserve = new char[kOutOfMemoryReserve];
  std::set_new_handler(on_out_of_memory);
  bool stdout_closed = hold_standard_descriptors();  // first, before anything opens a file
  // A plugin that crashes after its trial run is named, with the call that was running.
  doodle::install_crash_report();
  // Never freed: cout is flushed once more after main returns, and by exit() from anywhere.
  auto* output = new StdoutBuffer(stdout_closed);
  std::cout.rdbuf(output);
  if (::isatty(STDOUT_FILENO)) std::cout << std::unitbuf;  // a terminal sees each line as it comes
  Args args;
  int status = kExitBadInput;
  try {
    status = dispatch(argc, argv, args);
  } catch (const std::bad_alloc&) {
    // What was allocated is released by now; should the report itself not fit, a fixed line does.
    try {
      status = report_error(args, "", "out of memory");
    } catch (...) {
      std::fputs("doodle: error: out of memory\n", stderr);
      status = kExitBadInput;
    }
  } catch (const std::exception& error) {
    status = report_error(args, "", std::string("internal error: ") + error.what());
  }
  return finish_output(status, *output);
}
