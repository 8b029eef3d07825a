#include "coif/session/file_dialog.h"

#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstdlib>
#include <cstring>

#include <fmt/format.h>

extern char** environ;

namespace coif::session {

namespace fs = std::filesystem;

namespace {

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(),
                 [](unsigned char c) { return char(std::tolower(c)); });
  return s;
}

std::string join(const std::vector<std::string>& v, std::string_view sep) {
  std::string out;
  for (std::size_t i = 0; i < v.size(); ++i) {
    if (i) out += sep;
    out += v[i];
  }
  return out;
}

// A folder to start in gets a trailing '/': zenity then opens it instead of proposing its name
// as the file to save, and kdialog treats it the same way.
std::string start_argument(const DialogRequest& r) {
  if (r.start.empty()) return {};
  std::string s = r.start.string();
  std::error_code ec;
  if (fs::is_directory(r.start, ec) && !s.empty() && s.back() != '/') s += '/';
  return s;
}

bool executable_file(const fs::path& p) {
  std::error_code ec;
  return fs::is_regular_file(p, ec) && ::access(p.c_str(), X_OK) == 0;
}

}  // namespace

FileFilter project_filter() { return {"Coif projects", {"*.coif"}}; }
FileFilter image_filter() {
  return {"Images", {"*.png", "*.jpg", "*.jpeg", "*.tif", "*.tiff", "*.exr", "*.bmp"}};
}
FileFilter export_filter() { return {"Hair", {"*.glb", "*.gltf", "*.hair", "*.data", "*.usda"}}; }
FileFilter all_files_filter() { return {"All files", {"*"}}; }

std::string_view to_string(DialogTool t) {
  return t == DialogTool::Zenity ? "zenity" : "kdialog";
}

std::vector<DialogTool> find_dialog_tools(std::optional<std::string> path_env) {
  if (!path_env) {
    const char* p = std::getenv("PATH");
    path_env = p ? std::string(p) : std::string();
  }
  std::vector<std::string> dirs;
  std::size_t start = 0;
  while (start <= path_env->size()) {
    const std::size_t end = std::min(path_env->find(':', start), path_env->size());
    // An empty PATH entry means the current directory; a chooser is never looked up there.
    if (end > start) dirs.push_back(path_env->substr(start, end - start));
    start = end + 1;
  }
  std::vector<DialogTool> found;
  for (DialogTool tool : {DialogTool::Zenity, DialogTool::KDialog})
    for (const auto& d : dirs)
      if (executable_file(fs::path(d) / std::string(to_string(tool)))) {
        found.push_back(tool);
        break;
      }
  return found;
}

bool has_native_dialog() {
  const char* x = std::getenv("DISPLAY");
  const char* w = std::getenv("WAYLAND_DISPLAY");
  const bool display = (x && *x) || (w && *w);
  return display && !find_dialog_tools().empty();
}

std::vector<std::string> dialog_arguments(DialogTool tool, const DialogRequest& r) {
  std::vector<std::string> a;
  const std::string start = start_argument(r);
  if (tool == DialogTool::Zenity) {
    a = {"zenity", "--file-selection"};
    if (!r.title.empty()) a.push_back("--title=" + r.title);
    if (r.mode == DialogMode::Save) {
      a.push_back("--save");
      if (r.confirm_overwrite) a.push_back("--confirm-overwrite");
    } else if (r.mode == DialogMode::Folder) {
      a.push_back("--directory");
    }
    if (!start.empty()) a.push_back("--filename=" + start);
    if (r.mode != DialogMode::Folder)
      for (const FileFilter& f : r.filters)
        a.push_back("--file-filter=" + f.name + " | " + join(f.patterns, " "));
    return a;
  }
  a = {"kdialog"};
  if (!r.title.empty()) a.insert(a.end(), {"--title", r.title});
  switch (r.mode) {
    case DialogMode::Open: a.push_back("--getopenfilename"); break;
    case DialogMode::Save: a.push_back("--getsavefilename"); break;
    case DialogMode::Folder: a.push_back("--getexistingdirectory"); break;
  }
  // kdialog takes the start as a positional argument; "." when none, so a filter can follow.
  a.push_back(start.empty() ? std::string(".") : start);
  if (r.mode != DialogMode::Folder && !r.filters.empty()) {
    std::vector<std::string> lines;
    for (const FileFilter& f : r.filters) lines.push_back(join(f.patterns, " ") + "|" + f.name);
    a.push_back(join(lines, "\n"));
  }
  return a;
}

Result<std::optional<fs::path>> run_file_dialog(const DialogRequest& request) {
  const auto tools = find_dialog_tools();
  if (tools.empty())
    return not_found("no file chooser found: install zenity or kdialog, or use the built-in "
                     "file browser");
  const std::vector<std::string> args = dialog_arguments(tools.front(), request);
  std::vector<char*> argv;
  for (const auto& s : args) argv.push_back(const_cast<char*>(s.c_str()));
  argv.push_back(nullptr);

  int fds[2];
  if (::pipe(fds) != 0)
    return io_error(fmt::format("cannot start {}: pipe: {}", args[0], std::strerror(errno)));
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addclose(&actions, fds[0]);
  posix_spawn_file_actions_adddup2(&actions, fds[1], STDOUT_FILENO);
  posix_spawn_file_actions_addclose(&actions, fds[1]);
  pid_t pid = 0;
  const int err = posix_spawnp(&pid, args[0].c_str(), &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  ::close(fds[1]);
  if (err != 0) {
    ::close(fds[0]);
    return io_error(fmt::format("cannot start {}: {}", args[0], std::strerror(err)));
  }
  std::string out;
  char buf[4096];
  while (true) {
    const ssize_t n = ::read(fds[0], buf, sizeof buf);
    if (n > 0) out.append(buf, std::size_t(n));
    else if (n == 0 || errno != EINTR) break;
  }
  ::close(fds[0]);
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  if (!WIFEXITED(status))
    return io_error(fmt::format("{} stopped unexpectedly (signal {})", args[0],
                                WIFSIGNALED(status) ? WTERMSIG(status) : 0));
  const int code = WEXITSTATUS(status);
  if (code == 1) return std::optional<fs::path>{};  // the user cancelled
  if (code != 0)
    return io_error(fmt::format("{} failed with exit status {}", args[0], code));
  while (!out.empty() && (out.back() == '\n' || out.back() == '\r')) out.pop_back();
  if (out.empty()) return std::optional<fs::path>{};
  return std::optional<fs::path>{fs::path(out)};
}

fs::path with_default_extension(const fs::path& path, std::string_view extension) {
  if (path.empty() || path.has_extension()) return path;
  fs::path p = path;
  p += std::string(extension);
  return p;
}

Result<std::vector<DirEntry>> list_directory(const fs::path& dir, const ListOptions& options) {
  std::error_code ec;
  if (!fs::exists(dir, ec))
    return not_found(fmt::format("{}: no such folder", dir.string()));
  if (!fs::is_directory(dir, ec))
    return bad_input(fmt::format("{}: not a folder", dir.string()));
  std::vector<std::string> exts;
  for (const auto& e : options.extensions) exts.push_back(lower(e));

  std::vector<DirEntry> out;
  auto list_error = [&] {
    return io_error(fmt::format("{}: cannot list the folder: {}", dir.string(), ec.message()));
  };
  fs::directory_iterator it(dir, fs::directory_options::skip_permission_denied, ec);
  if (ec) return list_error();
  for (; it != fs::directory_iterator(); it.increment(ec)) {
    if (ec) return list_error();
    DirEntry e;
    e.name = it->path().filename().string();
    if (!options.show_hidden && !e.name.empty() && e.name[0] == '.') continue;
    std::error_code sec;
    const fs::file_status st = it->status(sec);  // follows links; broken ones fail here
    if (sec || !fs::exists(st)) continue;
    e.path = it->path();
    e.is_directory = fs::is_directory(st);
    if (!e.is_directory) {
      if (!fs::is_regular_file(st)) continue;  // sockets, devices: nothing the app can open
      if (!exts.empty() &&
          std::find(exts.begin(), exts.end(), lower(it->path().extension().string())) == exts.end())
        continue;
      e.size = it->file_size(sec);
      if (sec) e.size = 0;
    }
    out.push_back(std::move(e));
  }
  std::sort(out.begin(), out.end(), [](const DirEntry& a, const DirEntry& b) {
    if (a.is_directory != b.is_directory) return a.is_directory;
    const std::string la = lower(a.name), lb = lower(b.name);
    if (la != lb) return la < lb;
    return a.name < b.name;
  });
  return out;
}

}  // namespace coif::session
