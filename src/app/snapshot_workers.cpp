// A small pool of child processes (snapshot_workers.h): posix_spawn, stderr through a pipe
// each, poll() for output and exits, SIGTERM on stop.
#include "app/snapshot_workers.h"

#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <fcntl.h>
#include <poll.h>
#include <spawn.h>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>

#include "app/errors.h"

extern char** environ;

namespace ambient::app {
namespace {

using Clock = std::chrono::steady_clock;

struct Running {
  size_t index;        // into the commands
  pid_t pid;
  int err_fd;          // read end of the worker's stderr
  Clock::time_point start;
};

// the environment of a worker: ours, with LP_NUM_THREADS=1 when workers share the cores
std::vector<std::string> workerEnvironment(bool single_rasterizer) {
  std::vector<std::string> env;
  for (char** e = environ; *e; ++e) env.emplace_back(*e);
  if (single_rasterizer && !std::getenv("LP_NUM_THREADS")) env.emplace_back("LP_NUM_THREADS=1");
  return env;
}

std::vector<char*> pointers(std::vector<std::string>& v) {
  std::vector<char*> p;
  for (std::string& s : v) p.push_back(s.data());
  p.push_back(nullptr);
  return p;
}

// starts one worker with stdout on /dev/null and stderr into a pipe
Running spawnWorker(const std::string& exe, std::vector<std::string> args, std::vector<std::string>& env,
                    size_t index) {
  int fds[2];
  if (pipe2(fds, O_CLOEXEC) != 0) throw OutputError(std::string("snapshot: pipe: ") + std::strerror(errno));
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_addopen(&fa, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_adddup2(&fa, fds[1], STDERR_FILENO);
  args.insert(args.begin(), exe);
  std::vector<char*> argv = pointers(args), envp = pointers(env);
  pid_t pid = 0;
  const int rc = posix_spawn(&pid, exe.c_str(), &fa, nullptr, argv.data(), envp.data());
  posix_spawn_file_actions_destroy(&fa);
  close(fds[1]);
  if (rc != 0) {
    close(fds[0]);
    throw OutputError("snapshot: cannot start " + exe + ": " + std::strerror(rc));
  }
  fcntl(fds[0], F_SETFL, O_NONBLOCK);
  return {index, pid, fds[0], Clock::now()};
}

// reads what is there; false at end of file
bool drain(int fd, std::string& into) {
  char buf[4096];
  for (;;) {
    const ssize_t n = read(fd, buf, sizeof buf);
    if (n > 0) {
      if (into.size() < (1 << 16)) into.append(buf, static_cast<size_t>(n));
      continue;
    }
    if (n == 0) return false;
    return errno == EAGAIN || errno == EINTR;
  }
}

int exitCodeOf(int status) {
  if (WIFEXITED(status)) return WEXITSTATUS(status);
  if (WIFSIGNALED(status)) return 128 + WTERMSIG(status);
  return -1;
}

// the worker's pipe closed: reap it and record its result
void reap(const Running& r, std::vector<WorkerResult>& results) {
  close(r.err_fd);
  int status = 0;
  while (waitpid(r.pid, &status, 0) < 0 && errno == EINTR) {
  }
  results[r.index].exit_code = exitCodeOf(status);
  results[r.index].seconds = std::chrono::duration<double>(Clock::now() - r.start).count();
}

// waits up to 100 ms for output or an exit among the running workers, reaping those that ended
void pollOnce(std::vector<Running>& running, std::vector<WorkerResult>& results) {
  std::vector<pollfd> fds;
  for (const Running& r : running) fds.push_back({r.err_fd, POLLIN, 0});
  if (poll(fds.data(), fds.size(), 100) <= 0) return;
  for (size_t i = running.size(); i-- > 0;) {
    if (!fds[i].revents) continue;
    if (drain(running[i].err_fd, results[running[i].index].errors)) continue;
    reap(running[i], results);
    running.erase(running.begin() + static_cast<long>(i));
  }
}

}  // namespace

std::string selfPath() {
  char buf[4096];
  const ssize_t n = readlink("/proc/self/exe", buf, sizeof buf - 1);
  if (n <= 0) throw OutputError("snapshot: cannot find the ambient binary (/proc/self/exe)");
  return std::string(buf, static_cast<size_t>(n));
}

std::vector<WorkerResult> runWorkers(const std::vector<std::vector<std::string>>& commands, int jobs,
                                     const std::function<bool()>& stop) {
  if (jobs <= 0) jobs = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  const std::string exe = selfPath();
  std::vector<std::string> env = workerEnvironment(jobs > 1 && commands.size() > 1);
  std::vector<WorkerResult> results(commands.size());
  std::vector<Running> running;
  size_t next = 0;
  bool stopping = false;
  while (next < commands.size() || !running.empty()) {
    // on a stop, every running worker gets SIGTERM once and nothing new starts
    if (!stopping && stop()) {
      stopping = true;
      for (const Running& r : running) kill(r.pid, SIGTERM);
    }
    while (!stopping && next < commands.size() && static_cast<int>(running.size()) < jobs) {
      running.push_back(spawnWorker(exe, commands[next], env, next));
      ++next;
    }
    if (stopping && running.empty()) break;
    pollOnce(running, results);
  }
  return results;
}

}  // namespace ambient::app
