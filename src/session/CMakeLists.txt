# The window-free editing session of the desktop app (include/coif/session/): the document with
# undo and its file, autosave and recovery, the pipeline on a background thread with snapshots
# for drawing, exports, and the native file dialogs.
find_package(Threads REQUIRED)
coif_add_stage(session
  SOURCES edit_session.cpp autosave.cpp file_lock.cpp pipeline_worker.cpp export.cpp file_dialog.cpp
          step_editor.cpp
  PUBLIC_DEPS coif::core coif::project coif::pipeline coif::growth coif::volume coif::styling glm::glm
              Threads::Threads
  PRIVATE_DEPS coif::io coif::sketch coif::head fmt::fmt nlohmann_json::nlohmann_json)
