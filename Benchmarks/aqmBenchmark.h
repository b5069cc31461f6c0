// Helpers shared by the benchmark programs.
#ifndef aqmBenchmark_h
#define aqmBenchmark_h

#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <functional>
#include <sstream>
#include <string>
#include <vector>

namespace aqmbench
{
/// The sizes to run: `defaults`, or the comma-separated list after `option` on the command line
/// (argv[2] option, argv[3] list).
inline std::vector<int> Sizes(int argc, char* argv[], const char* option, std::vector<int> defaults)
{
  if (argc >= 4 && std::string(argv[2]) == option)
  {
    defaults.clear();
    std::stringstream ss(argv[3]);
    std::string item;
    while (std::getline(ss, item, ','))
    {
      defaults.push_back(std::atoi(item.c_str()));
    }
  }
  return defaults;
}

/// Runs f in a child process and returns what it returned (so that each run's peak memory, the
/// child's maximum resident set, is its own).
inline std::string InChild(const std::function<std::string()>& f)
{
  int fd[2];
  if (pipe(fd) != 0)
  {
    return "pipe failed";
  }
  const pid_t pid = fork();
  if (pid == 0)
  {
    close(fd[0]);
    const std::string s = f();
    if (write(fd[1], s.data(), s.size()) < 0)
    {
      _exit(1);
    }
    close(fd[1]);
    _exit(0);
  }
  close(fd[1]);
  std::string out;
  char buf[4096];
  ssize_t n;
  while ((n = read(fd[0], buf, sizeof(buf))) > 0)
  {
    out.append(buf, static_cast<size_t>(n));
  }
  close(fd[0]);
  int status = 0;
  waitpid(pid, &status, 0);
  return out;
}
}

#endif
