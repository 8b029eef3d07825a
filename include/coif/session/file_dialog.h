#pragma once
// Open and save dialogs through the desktop's own chooser (zenity on GNOME-like desktops,
// kdialog on KDE) when one is on PATH, and a directory listing for the app's in-app browser
// where neither is (has_native_dialog() == false).
//
// The chooser is started with posix_spawnp and an argument vector, never through a shell, so
// titles, folders and file names with spaces, quotes or '$' reach it unchanged: there is no
// quoting to get wrong. Its standard output (the chosen path) is read through a pipe.
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "coif/core/result.h"

namespace coif::session {

/// One entry of a dialog's file-type menu: "Coif projects" with {"*.coif"}.
struct FileFilter {
  std::string name;                   ///< shown to the user
  std::vector<std::string> patterns;  ///< glob patterns, e.g. "*.png"
};

/// The filters the app uses.
FileFilter project_filter();  ///< "Coif projects": *.coif
FileFilter image_filter();    ///< "Images": *.png *.jpg *.jpeg *.tif *.tiff *.exr *.bmp
FileFilter export_filter();   ///< "Hair": *.glb *.gltf *.hair *.data *.usda
FileFilter all_files_filter();///< "All files": *

enum class DialogMode { Open, Save, Folder };
enum class DialogTool { Zenity, KDialog };
std::string_view to_string(DialogTool t);

struct DialogRequest {
  DialogMode mode = DialogMode::Open;
  std::string title;                 ///< window title, e.g. "Open project"
  std::filesystem::path start;       ///< folder to start in, or a file name to suggest (Save)
  std::vector<FileFilter> filters;   ///< in menu order; the first is selected
  bool confirm_overwrite = true;     ///< Save: ask before replacing a file (zenity's flag)
};

/// The chooser programs found on `path_env` (a PATH value; nullopt = the process's PATH), in
/// order of preference: zenity first, then kdialog. Only executable regular files count.
std::vector<DialogTool> find_dialog_tools(std::optional<std::string> path_env = std::nullopt);
/// True when a chooser is on PATH and there is a display to show it on (DISPLAY or
/// WAYLAND_DISPLAY set).
bool has_native_dialog();

/// The argument vector for `tool` (argv[0] is the program name: "zenity" or "kdialog").
/// zenity:  --file-selection --title=T [--save [--confirm-overwrite] | --directory]
///          [--filename=START] --file-filter=NAME | P1 P2 ...   (one per filter)
/// kdialog: --title T --getopenfilename|--getsavefilename|--getexistingdirectory START
///          "P1 P2|NAME\nP1|NAME..."
/// A folder to start in is passed with a trailing '/' so zenity opens it rather than
/// suggesting its name.
std::vector<std::string> dialog_arguments(DialogTool tool, const DialogRequest& request);

/// Runs the first chooser found and waits for it. The chosen path; nullopt when the user
/// cancelled. An error when no chooser is available or it could not be started or failed (the
/// app then falls back to its in-app browser).
Result<std::optional<std::filesystem::path>> run_file_dialog(const DialogRequest& request);

/// `path` with `extension` (".coif") appended when it has none: choosers return what was
/// typed, often without one.
std::filesystem::path with_default_extension(const std::filesystem::path& path,
                                             std::string_view extension);

/// One entry of list_directory.
struct DirEntry {
  std::string name;              ///< file name only
  std::filesystem::path path;    ///< dir / name
  bool is_directory = false;     ///< folders (and links to folders)
  std::uintmax_t size = 0;       ///< bytes (files)
};

struct ListOptions {
  /// Files kept: those whose extension (case-insensitive, with the dot: ".png") is listed;
  /// empty = every file. Folders are always listed.
  std::vector<std::string> extensions;
  bool show_hidden = false;      ///< names starting with '.'
};

/// The folder's entries for the in-app browser: folders first, then files, each group sorted
/// by name case-insensitively (ties: byte order). Broken links and entries that cannot be
/// examined are skipped. NotFound / Io errors name the folder.
Result<std::vector<DirEntry>> list_directory(const std::filesystem::path& dir,
                                             const ListOptions& options = {});

}  // namespace coif::session
