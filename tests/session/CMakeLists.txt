coif_add_test(session_tests
  SOURCES edit_session_test.cpp autosave_test.cpp pipeline_worker_test.cpp export_test.cpp
          file_dialog_test.cpp step_editor_test.cpp
  LIBS coif::session coif::io coif::project coif::styling)
