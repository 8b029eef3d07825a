#include "run_command.h"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>

extern char** environ;

namespace coif::test {
namespace {

std::string read_all(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

}  // namespace

std::string coif_binary() {
  // COIF_BINARY overrides the binary this suite was built against (to test an installed copy).
  if (const char* b = std::getenv("COIF_BINARY")) return b;
  return COIF_BINARY_PATH;
}

CommandResult run_coif(const std::vector<std::string>& args,
                       const std::vector<std::string>& extra_env) {
  const std::string bin = coif_binary();
  char out_tmpl[] = "/tmp/coif-cli-out-XXXXXX";
  char err_tmpl[] = "/tmp/coif-cli-err-XXXXXX";
  const int out_fd = mkstemp(out_tmpl);
  const int err_fd = mkstemp(err_tmpl);

  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, out_fd, STDOUT_FILENO);
  posix_spawn_file_actions_adddup2(&actions, err_fd, STDERR_FILENO);
  posix_spawn_file_actions_addopen(&actions, STDIN_FILENO, "/dev/null", O_RDONLY, 0);

  std::vector<std::string> argv_storage{bin};
  argv_storage.insert(argv_storage.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (auto& a : argv_storage) argv.push_back(a.data());
  argv.push_back(nullptr);

  std::vector<std::string> env_storage;
  for (char** e = environ; *e != nullptr; ++e) env_storage.emplace_back(*e);
  for (const auto& assignment : extra_env) {
    const std::string name = assignment.substr(0, assignment.find('=') + 1);
    std::erase_if(env_storage, [&](const std::string& s) { return s.rfind(name, 0) == 0; });
    env_storage.push_back(assignment);
  }
  std::vector<char*> envp;
  for (auto& e : env_storage) envp.push_back(e.data());
  envp.push_back(nullptr);

  pid_t pid = 0;
  CommandResult result;
  if (posix_spawn(&pid, bin.c_str(), &actions, nullptr, argv.data(), envp.data()) == 0) {
    int wstatus = 0;
    waitpid(pid, &wstatus, 0);
    if (WIFEXITED(wstatus)) result.status = WEXITSTATUS(wstatus);
  }
  posix_spawn_file_actions_destroy(&actions);
  close(out_fd);
  close(err_fd);
  result.out = read_all(out_tmpl);
  result.err = read_all(err_tmpl);
  std::remove(out_tmpl);
  std::remove(err_tmpl);
  return result;
}

}  // namespace coif::test
