#include "app/util/process.h"

#include <fcntl.h>
#include <poll.h>
#include <spawn.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <memory>

#include "app/util/lang.h"
#include "app/util/run_dir.h"

extern char** environ;

namespace imubench {

namespace {

struct Pipe {
  int r = -1, w = -1;
  Pipe() {
    int fds[2];
    if (::pipe2(fds, O_CLOEXEC) != 0) throw std::runtime_error(std::string("pipe: ") + std::strerror(errno));
    r = fds[0];
    w = fds[1];
  }
  ~Pipe() {
    closeR();
    closeW();
  }
  void closeR() {
    if (r >= 0) ::close(r);
    r = -1;
  }
  void closeW() {
    if (w >= 0) ::close(w);
    w = -1;
  }
};

void sleepMs(int ms) {
  struct timespec ts {0, ms * 1000000L};
  ::nanosleep(&ts, nullptr);
}

// Spawns argv with the file actions `fa`; the child gets default signal dispositions and no mask.
pid_t spawn(const std::vector<std::string>& argv, posix_spawn_file_actions_t* fa) {
  if (argv.empty()) throw std::logic_error("runProcess: empty argv");
  std::vector<char*> args;
  for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  posix_spawnattr_t attr;
  posix_spawnattr_init(&attr);
  sigset_t def, none;
  sigemptyset(&def);
  for (int sig : {SIGINT, SIGTERM, SIGPIPE, SIGHUP, SIGQUIT, SIGCHLD}) sigaddset(&def, sig);
  sigemptyset(&none);
  posix_spawnattr_setsigdefault(&attr, &def);
  posix_spawnattr_setsigmask(&attr, &none);
  posix_spawnattr_setflags(&attr, POSIX_SPAWN_SETSIGDEF | POSIX_SPAWN_SETSIGMASK);
  pid_t pid = -1;
  const int rc = ::posix_spawnp(&pid, args[0], fa, &attr, args.data(), environ);
  posix_spawnattr_destroy(&attr);
  if (rc != 0) {
    if (rc == ENOENT) throw SpawnError(argv[0] + msgText(": not found in PATH", ": introuvable dans le PATH"));
    throw SpawnError(argv[0] + msgText(": cannot start: ", ": impossible de le lancer : ") + std::strerror(rc));
  }
  return pid;
}

// The peak resident set of pid's current program (VmHWM, kB), 0 if unreadable. Not wait4's ru_maxrss: that keeps the
// high-water mark of the memory the child shared with this process before its exec (posix_spawn's vfork), so a child
// of a 70 MB bench would never report less than 70 MB.
long peakRssKb(pid_t pid) {
  std::FILE* f = std::fopen(("/proc/" + std::to_string(pid) + "/status").c_str(), "r");
  if (!f) return 0;
  char line[256];
  long kb = 0;
  while (std::fgets(line, sizeof(line), f))
    if (std::strncmp(line, "VmHWM:", 6) == 0) kb = std::strtol(line + 6, nullptr, 10);
  std::fclose(f);
  return kb;
}

// Waits for pid; on a stop request sends SIGTERM (SIGKILL after 2 s), reaps it and throws Interrupted.
ProcessResult reap(pid_t pid) {
  ProcessResult r;
  bool stopping = false;
  int waited_ms = 0;
  for (;;) {
    r.max_rss_kb = std::max(r.max_rss_kb, peakRssKb(pid));  // sampled every 10 ms while it runs
    const pid_t got = ::waitpid(pid, &r.status, WNOHANG);
    if (got == pid) break;
    if (got < 0 && errno != EINTR) throw std::runtime_error(std::string("wait: ") + std::strerror(errno));
    if (stopRequested() && !stopping) {
      ::kill(pid, SIGTERM);
      stopping = true;
      waited_ms = 0;
    }
    if (stopping && waited_ms >= 2000) ::kill(pid, SIGKILL);
    sleepMs(10);
    waited_ms += 10;
  }
  if (stopping || stopRequested()) throw Interrupted("interrupted");
  return r;
}

// The child's standard streams: a pipe for each one fed or captured (nullptr otherwise).
struct ChildPipes {
  std::unique_ptr<Pipe> in, out, err;
};

// Sets up fa so the child reads o.input (or /dev/null) and writes stdout/stderr as o asks.
ChildPipes routeStreams(const ProcessOptions& o, posix_spawn_file_actions_t* fa) {
  ChildPipes p;
  if (!o.input.empty()) {
    p.in = std::make_unique<Pipe>();
    posix_spawn_file_actions_adddup2(fa, p.in->r, 0);
  } else {
    posix_spawn_file_actions_addopen(fa, 0, "/dev/null", O_RDONLY, 0);
  }
  auto route = [&](ProcessOptions::Out how, int fd, std::unique_ptr<Pipe>& pipe) {
    if (how == ProcessOptions::Out::Capture) {
      pipe = std::make_unique<Pipe>();
      posix_spawn_file_actions_adddup2(fa, pipe->w, fd);
    } else if (how == ProcessOptions::Out::Null) {
      posix_spawn_file_actions_addopen(fa, fd, "/dev/null", O_WRONLY, 0);
    }
  };
  route(o.out, 1, p.out);
  if (o.err_to_out)
    posix_spawn_file_actions_adddup2(fa, 1, 2);
  else
    route(o.err, 2, p.err);
  if (!o.cwd.empty()) posix_spawn_file_actions_addchdir_np(fa, o.cwd.c_str());
  return p;
}

// Feeds stdin and drains stdout/stderr together (either side may fill its pipe first) into r.out/r.err until every
// pipe is closed; true if it stopped early on a stop request.
bool pump(ChildPipes& p, const std::string& input, ProcessResult& r) {
  size_t written = 0;
  for (;;) {
    struct pollfd fds[3];
    int n = 0, iin = -1, iout = -1, ierr = -1;
    if (p.in && p.in->w >= 0) {
      if (written == input.size()) {
        p.in->closeW();
      } else {
        iin = n;
        fds[n++] = {p.in->w, POLLOUT, 0};
      }
    }
    if (p.out && p.out->r >= 0) {
      iout = n;
      fds[n++] = {p.out->r, POLLIN, 0};
    }
    if (p.err && p.err->r >= 0) {
      ierr = n;
      fds[n++] = {p.err->r, POLLIN, 0};
    }
    if (n == 0) return false;
    if (stopRequested()) return true;
    const int rc = ::poll(fds, static_cast<nfds_t>(n), 100);
    if (rc < 0 && errno != EINTR) throw std::runtime_error(std::string("poll: ") + std::strerror(errno));
    if (rc <= 0) continue;
    if (iin >= 0 && fds[iin].revents) {
      const ssize_t w = ::write(p.in->w, input.data() + written, input.size() - written);
      if (w > 0) written += static_cast<size_t>(w);
      else if (w < 0 && errno != EINTR && errno != EAGAIN) p.in->closeW();  // EPIPE: it stopped reading
    }
    auto drain = [&](int idx, std::unique_ptr<Pipe>& pipe, std::string& to) {
      if (idx < 0 || !fds[idx].revents) return;
      char buf[8192];
      const ssize_t got = ::read(pipe->r, buf, sizeof(buf));
      if (got > 0) to.append(buf, static_cast<size_t>(got));
      else if (got == 0 || (errno != EINTR && errno != EAGAIN)) pipe->closeR();
    };
    drain(iout, p.out, r.out);
    drain(ierr, p.err, r.err);
  }
}

}  // namespace

bool ProcessResult::ok() const { return WIFEXITED(status) && WEXITSTATUS(status) == 0; }

std::string ProcessResult::describe() const {
  if (WIFEXITED(status)) return msgText("exit code ", "code de sortie ") + std::to_string(WEXITSTATUS(status));
  if (WIFSIGNALED(status)) return msgText("killed by signal ", "tué par le signal ") + std::to_string(WTERMSIG(status));
  return msgText("status ", "état ") + std::to_string(status);
}

ProcessResult runProcess(const std::vector<std::string>& argv, const ProcessOptions& o) {
  if (stopRequested()) throw Interrupted("interrupted");
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  struct Guard {
    posix_spawn_file_actions_t* fa;
    ~Guard() { posix_spawn_file_actions_destroy(fa); }
  } guard{&fa};
  ChildPipes p = routeStreams(o, &fa);
  const pid_t pid = spawn(argv, &fa);
  if (p.in) p.in->closeR();
  if (p.out) p.out->closeW();
  if (p.err) p.err->closeW();
  ProcessResult r;
  const bool interrupted = pump(p, o.input, r);
  // Closing our ends first: a child still writing gets EPIPE rather than blocking forever.
  p.in.reset();
  p.out.reset();
  p.err.reset();
  if (interrupted) ::kill(pid, SIGTERM);
  ProcessResult w = reap(pid);  // throws Interrupted on a stop request
  w.out = std::move(r.out);
  w.err = std::move(r.err);
  return w;
}

bool inPath(const std::string& program) {
  if (program.find('/') != std::string::npos) return ::access(program.c_str(), X_OK) == 0;
  const char* path = std::getenv("PATH");
  const std::string dirs = path ? path : "/bin:/usr/bin";
  for (size_t from = 0;;) {
    const size_t colon = dirs.find(':', from);
    std::string dir = dirs.substr(from, colon == std::string::npos ? std::string::npos : colon - from);
    if (dir.empty()) dir = ".";
    const std::string file = dir + "/" + program;
    struct stat st {};
    if (::stat(file.c_str(), &st) == 0 && S_ISREG(st.st_mode) && ::access(file.c_str(), X_OK) == 0) return true;
    if (colon == std::string::npos) return false;
    from = colon + 1;
  }
}

PipedProcess::PipedProcess(const std::vector<std::string>& argv) {
  if (stopRequested()) throw Interrupted("interrupted");
  // A child that dies must show as a write error (EPIPE), not kill this process; the child itself gets SIGPIPE's default.
  std::signal(SIGPIPE, SIG_IGN);
  Pipe p;
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_adddup2(&fa, p.r, 0);
  try {
    pid_ = spawn(argv, &fa);
  } catch (...) {
    posix_spawn_file_actions_destroy(&fa);
    throw;
  }
  posix_spawn_file_actions_destroy(&fa);
  fd_ = p.w;
  p.w = -1;
}

PipedProcess::~PipedProcess() {
  if (pid_ < 0) return;
  if (fd_ >= 0) ::close(fd_);
  ::kill(pid_, SIGTERM);
  int status = 0;
  while (::waitpid(pid_, &status, 0) < 0 && errno == EINTR) {
  }
}

bool PipedProcess::write(const void* data, size_t n) {
  const char* p = static_cast<const char*>(data);
  while (n > 0) {
    if (stopRequested()) throw Interrupted("interrupted");
    const ssize_t w = ::write(fd_, p, n);
    if (w < 0) {
      if (errno == EINTR) continue;
      if (stopRequested()) throw Interrupted("interrupted");
      return false;
    }
    p += w;
    n -= static_cast<size_t>(w);
  }
  return true;
}

ProcessResult PipedProcess::finish() {
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
  const pid_t pid = pid_;
  pid_ = -1;
  return reap(pid);
}

}  // namespace imubench
