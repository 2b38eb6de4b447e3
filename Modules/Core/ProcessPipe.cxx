#include "ProcessPipe.h"

#include <cerrno>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <fcntl.h>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

namespace articulate
{
ProcessPipe::ProcessPipe(const std::vector<std::string>& argv)
  : Program(argv.empty() ? std::string() : argv[0])
{
  if (argv.empty())
  {
    throw std::runtime_error("ProcessPipe: no program");
  }
  char errorTemplate[] = "/tmp/articulate-process-XXXXXX";
  const int errorFile = ::mkstemp(errorTemplate);
  if (errorFile < 0)
  {
    throw std::runtime_error("cannot make a temporary file for " + this->Program + "'s messages");
  }
  this->ErrorFile = errorTemplate;
  int pipeEnds[2];
  if (::pipe(pipeEnds) != 0)
  {
    ::close(errorFile);
    throw std::runtime_error("cannot open a pipe to " + this->Program);
  }
  std::vector<char*> args;
  for (const std::string& a : argv)
  {
    args.push_back(const_cast<char*>(a.c_str()));
  }
  args.push_back(nullptr);
  const pid_t child = ::fork();
  if (child == 0)
  {
    ::dup2(pipeEnds[0], STDIN_FILENO);
    ::dup2(errorFile, STDERR_FILENO);
    ::dup2(errorFile, STDOUT_FILENO);
    ::close(pipeEnds[0]);
    ::close(pipeEnds[1]);
    ::close(errorFile);
    ::execvp(args[0], args.data());
    const char message[] = "cannot be started (not installed?)\n";
    (void)!::write(STDERR_FILENO, message, sizeof(message) - 1);
    ::_exit(127);
  }
  ::close(pipeEnds[0]);
  ::close(errorFile);
  if (child < 0)
  {
    ::close(pipeEnds[1]);
    throw std::runtime_error("cannot start " + this->Program);
  }
  this->Process = child;
  this->Input = pipeEnds[1];
}

ProcessPipe::~ProcessPipe()
{
  if (this->Input >= 0)
  {
    ::close(this->Input);
  }
  if (this->Process > 0)
  {
    ::kill(this->Process, SIGKILL);
    ::waitpid(this->Process, nullptr, 0);
  }
  if (!this->ErrorFile.empty())
  {
    ::unlink(this->ErrorFile.c_str());
  }
}

void ProcessPipe::Write(const void* data, std::size_t size)
{
  // A program that exits early must give an error here, not kill us.
  struct sigaction ignore = {};
  struct sigaction previous = {};
  ignore.sa_handler = SIG_IGN;
  ::sigaction(SIGPIPE, &ignore, &previous);
  const char* at = static_cast<const char*>(data);
  while (size > 0)
  {
    const ssize_t written = ::write(this->Input, at, size);
    if (written < 0 && errno == EINTR)
    {
      continue;
    }
    if (written <= 0)
    {
      ::sigaction(SIGPIPE, &previous, nullptr);
      throw std::runtime_error(this->Program + " stopped reading: " + this->Said());
    }
    at += written;
    size -= static_cast<std::size_t>(written);
  }
  ::sigaction(SIGPIPE, &previous, nullptr);
}

void ProcessPipe::Finish()
{
  ::close(this->Input);
  this->Input = -1;
  int status = 0;
  while (::waitpid(this->Process, &status, 0) < 0 && errno == EINTR)
  {
  }
  this->Process = -1;
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0)
  {
    throw std::runtime_error(this->Program + " failed: " + this->Said());
  }
}

std::string ProcessPipe::Said() const
{
  std::ifstream in(this->ErrorFile);
  std::string line;
  std::string last;
  while (std::getline(in, line))
  {
    if (!line.empty())
    {
      last = line;
    }
  }
  return last.empty() ? "it said nothing" : last;
}

std::string ProcessPipe::Output() const
{
  std::ifstream in(this->ErrorFile, std::ios::binary);
  std::ostringstream all;
  all << in.rdbuf();
  return all.str();
}

bool ProcessPipe::Available(const std::string& program)
{
  if (program.find('/') != std::string::npos)
  {
    return ::access(program.c_str(), X_OK) == 0;
  }
  const char* path = std::getenv("PATH");
  std::istringstream folders(path ? path : "");
  for (std::string folder; std::getline(folders, folder, ':');)
  {
    if (!folder.empty() && ::access((folder + "/" + program).c_str(), X_OK) == 0)
    {
      return true;
    }
  }
  return false;
}
} // namespace articulate
