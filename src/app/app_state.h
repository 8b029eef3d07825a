#pragma once
// The app's state, shared by its source files: app.cpp (main loop, input routing, document
// actions), panel.cpp (the tool panel and menus), photo_views.cpp (photo views: the composed
// photo and their overlays), view3d.cpp (the 3D view: preview and full-quality requests,
// its overlays). Everything here lives on the UI thread; the pipeline worker and the render
// service have their own threads and hand over immutable results.
#include <array>
#include <chrono>
#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <glm/vec2.hpp>
#include <imgui.h>

#include "app.h"
#include "coif/head/mesh_arrays.h"
#include "coif/render/level_of_detail.h"
#include "coif/session/autosave.h"
#include "coif/session/edit_session.h"
#include "coif/session/pipeline_worker.h"
#include "coif/tools/align_tool.h"
#include "coif/tools/depth_drag.h"
#include "coif/tools/mask_brush.h"
#include "coif/tools/navigation.h"
#include "coif/tools/orbit_camera.h"
#include "coif/tools/selection_set.h"
#include "coif/tools/selection_tool.h"
#include "coif/tools/stroke_tool.h"
#include "coif/tools/template_tool.h"
#include "coif/tools/tie_tool.h"
#include "coif/tools/view2d.h"
#include "coif/tools/volume_tool.h"
#include "frame_choice.h"
#include "render_service.h"
#include "ui_backend.h"
#include "window_context.h"

namespace coif::head {
class HeadModel;
}

namespace coif::app {

/// The four view slots of the layout (the paper's Fig. 2): three photo views and the 3D view.
enum class Slot { Front = 0, Side = 1, Back = 2, Perspective = 3 };
inline constexpr int kSlotCount = 4;
const char* slot_name(Slot s);

/// What the left mouse button does in the views.
enum class ToolMode { Sketch, Align, Volume, Template, Mask, Select, Tie };

/// A rectangle in ImGui (window) coordinates.
struct Rect {
  ImVec2 min{0, 0}, max{0, 0};
  float width() const { return max.x - min.x; }
  float height() const { return max.y - min.y; }
  bool contains(ImVec2 p) const { return p.x >= min.x && p.y >= min.y && p.x < max.x && p.y < max.y; }
};

/// A photo view's composed pixels (photo through its alignment and the view's pan/zoom, with
/// the orientation overlay) and what they were composed from, to recompose only on change.
struct PhotoLayer {
  std::string photo;                 ///< resolved photo path the pixels came from
  std::vector<std::uint8_t> rgba;    ///< photo, RGBA8 sRGB, photo_size
  glm::ivec2 photo_size{0};
  std::vector<std::uint8_t> field_rgba;  ///< orientation overlay in photo space, or empty
  const void* field_source = nullptr;    ///< the ViewField it was made from
  std::string error;                 ///< why the photo could not be shown
  // The hair-mask overlay in photo space (photo_size, RGBA8, straight alpha): what the hull's
  // mask (from the pipeline's snapshot) leaves out shaded and its edge outlined, then the view's
  // brush edits (add green, remove red, later edits win) with the stroke being painted on top;
  // made from the copies below and rebuilt only when they change.
  std::vector<std::uint8_t> mask_rgba;
  std::shared_ptr<const std::vector<session::ViewMask>> mask_source;  ///< snapshot masks it shows
  std::vector<project::MaskEdit> mask_edits;    ///< the document's edits the overlay shows
  std::optional<project::MaskEdit> mask_active; ///< the brush stroke it shows, if any
  std::uint64_t mask_version = 0;               ///< raised on every rebuild (the compose key)
};

struct ComposedView {
  std::vector<std::uint8_t> rgba;  ///< framebuffer pixels of the view rectangle
  int width = 0, height = 0;
  std::string key;                 ///< inputs it was composed from
};

/// A stroke edit waiting to be seen in the 3D view (the edit-to-view latency benchmark).
struct PendingLatency {
  std::uint64_t revision = 0;
  std::chrono::steady_clock::time_point released;
  std::optional<double> preview_ms;  ///< when the first (level-of-detail) frame showed the edit
  const char* what = "stroke edit";  ///< how the log names the edit ("styling parameter change")
};

/// The in-app file browser (used when neither zenity nor kdialog is installed).
struct Browser {
  bool open = false;
  bool save = false;
  std::string title;
  std::filesystem::path dir;
  std::string name;  ///< typed file name
  std::vector<std::string> extensions;
  std::function<void(const std::filesystem::path&)> on_choose;
};

/// A GLFW input event as it arrived. Dear ImGui 1.86 only sees the state of keys and buttons
/// once a frame, so a press and release within one frame (xdotool, fast clicks) would be lost;
/// the views and shortcuts read this queue instead.
struct RawEvent {
  enum Kind { Key, Button, Scroll } kind = Key;
  int code = 0;    ///< GLFW key or mouse button
  int action = 0;  ///< GLFW_PRESS, GLFW_RELEASE, GLFW_REPEAT
  int mods = 0;    ///< GLFW_MOD_* bits
  ImVec2 pos{0, 0};  ///< cursor, window coordinates
  float wheel = 0;
};

/// Whether a frame's raw events hold a press (or repeat) of `key` with exactly these modifiers.
bool pressed(const std::vector<RawEvent>& events, int key, int mods, bool repeat = false);

class App {
 public:
  explicit App(const AppOptions& options);
  int run();

  // ---- app.cpp: document actions (every edit goes through the session's history)
  void apply(project::Command command, bool seal = false);
  void apply_all(std::vector<project::Command> commands);
  void undo();
  void redo();
  bool open_project(const std::filesystem::path& path);
  bool save();
  void save_as(const std::filesystem::path& path);
  void export_to(const std::filesystem::path& path);
  void screenshot_view(Slot slot, const std::filesystem::path& path);
  /// Maximises one view (nullopt: the four-view layout); the views frame the head again.
  void set_maximised(std::optional<Slot> slot);
  void connect_selected();
  void set_photo(Slot slot, const std::filesystem::path& photo);
  void ask_path(const std::string& title, bool save, std::vector<std::string> extensions,
                std::function<void(const std::filesystem::path&)> on_choose);
  void status(std::string text, bool error = false);
  /// Clears the status line once its message no longer holds (see StatusSource).
  void expire_status();
  int doc_view(Slot slot) const;  ///< the document view a photo slot shows, -1 when none
  project::ViewSide slot_side(Slot slot) const;

  // ---- panel.cpp
  void draw_menu_bar();
  void draw_panel(const Rect& area);
  void draw_status_bar(const Rect& area);
  void draw_popups();
  void draw_browser();

  // ---- photo_views.cpp
  void update_photo_layer(Slot slot);
  const ComposedView& compose_photo_view(Slot slot, const Rect& r, ImVec2 fb_scale);
  void draw_photo_overlays(Slot slot, const Rect& r, ImDrawList* dl);
  /// The Template tool's handles of the selected template in a view (axes red, green, blue).
  void draw_template_handles(const tools::ScreenProjection& projection, const Rect& r, ImDrawList* dl);
  /// Every tie's ring, and the tie tool's handles while it is the tool (view3d.cpp).
  void draw_ties(const tools::ScreenProjection& projection, const Rect& r, ImDrawList* dl);
  void photo_view_input(Slot slot, const Rect& r);
  /// Rebuilds the slot's hair-mask overlay when its view's edits or the brush stroke changed.
  void update_mask_overlay(Slot slot);
  /// The Mask tool's brush circle under the cursor (radius in photo pixels, drawn at the view's zoom).
  void draw_mask_brush(Slot slot, const Rect& r, ImDrawList* dl);
  void fit_photo_view(Slot slot, const Rect& r);
  tools::PhotoViewContext photo_context(Slot slot, const Rect& r) const;
  const std::vector<std::vector<glm::dvec2>>& silhouette(project::ViewSide side, double yaw);
  /// What a photo view frames: the head's silhouette, down to the shoulders (head-view cm);
  /// nullopt before the head is loaded.
  std::optional<std::pair<glm::dvec2, glm::dvec2>> head_box(Slot slot);
  /// The document view a photo slot shows, or (none yet) a view of the slot's side: what its
  /// projection and silhouette come from.
  project::View slot_view(Slot slot) const;

  // ---- photo_hair.cpp: the built hair drawn over each photo, from the view's own camera
  void request_photo_hair(Slot slot, const Rect& r, ImVec2 fb_scale);
  void take_photo_hair();
  /// Blends the slot's hair image over `out` (the composed photo, RGBA8, view size).
  void blend_photo_hair(Slot slot, ComposedView& out);

  // ---- view_feedback.cpp
  /// Why the hair shown is not the document's (an update running or failed), or nullopt.
  std::optional<std::string> hair_out_of_date() const;
  /// The out-of-date mark (3D view) and the cursor readout in cm (every view).
  void draw_feedback(Slot slot, const Rect& r, ImDrawList* dl);

  // ---- panel_sketch.cpp: suggested strokes and the photo weights (issue 13)
  void draw_sketch_suggestions();
  void draw_photo_weights();
  /// Suggests `count` strokes in the slot's view and adds them as one undo step.
  void suggest_strokes_in(Slot slot, int count);
  int suggest_slot = 0;    ///< Front, Side, Back
  int suggest_count = 20;
  std::shared_ptr<const head::HeadModel> suggest_head;  ///< loaded on the first suggestion
  std::optional<project::Head> suggest_head_key;        ///< the document head it was loaded from

  // ---- styling_panel.cpp: the Selection and Styling sections of the panel
  void draw_selection_panel();
  void draw_styling_panel();
  /// Adds a step of `tool_id` on the current selection (or all the hair).
  void add_styling_step(const std::string& tool_id, bool all_hair);
  /// The current selection as a step stores it (selection_set.h).
  project::Selection current_selection();
  /// Records the last ImGui item's rectangle under `name`; log_anchors() logs them when they
  /// moved ("anchors: name x y w h ..."): the end-to-end tests aim their clicks by them.
  void anchor(const std::string& name);
  void log_anchors();

  // ---- selection_overlay.cpp: the hair selection tool in every view, its mask, its drawing
  /// One event of the Select tool in a view with projection `sp` (photo views: orthographic).
  void selection_input(Slot slot, const tools::InputEvent& e, const tools::ScreenProjection& sp);
  /// The current selection over the shown strands (cached by selection version and strands);
  /// nullptr when there is no hair or the selection cannot be evaluated.
  const styling::Mask* selection_mask();
  /// Selected strands highlighted and the shape being drawn, in any view.
  void draw_selection(Slot slot, const tools::ScreenProjection& sp, const Rect& r, ImDrawList* dl);
  /// Centre of the head's bounds (the near-side plane goes through it), cm.
  glm::dvec3 head_center() const;

  // ---- view3d.cpp
  const ComposedView& view3d_pixels(const Rect& r, ImVec2 fb_scale);
  void draw_view3d_overlays(const Rect& r, ImDrawList* dl);
  /// Full-quality settings at w x h: the panel's render_settings with the project's lights and
  /// hair colour, and the preview's density compensation.
  render::RenderSettings full_render_settings(int w, int h) const;
  /// Strands each drawn strand stands for: project count / preview count with
  /// --preview-strands, else 1.
  float preview_density() const;
  void view3d_input(const Rect& r);
  void frame_all(const Rect& r);
  tools::VolumeBounds volume_bounds() const;

  // ---- state
  AppOptions options;
  std::unique_ptr<WindowContext> window;
  std::unique_ptr<UiBackend> ui;
  std::unique_ptr<RenderService> renderer;
  session::EditSession session;
  session::PipelineWorker worker;
  session::Autosave autosave;
  std::optional<session::Recovery> recovery_offer;
  std::shared_ptr<const session::PipelineSnapshot> snapshot;
  std::uint64_t submitted_revision = 0;

  ToolMode tool = ToolMode::Sketch;
  tools::NavigationPreset preset = tools::NavigationPreset::Blender;
  tools::StrokeTool strokes;
  tools::DepthDrag depth_drag;
  tools::AlignTool align;
  tools::VolumeTool volume_tool;
  tools::TemplateTool template_tool;
  tools::TieTool tie_tool;
  tools::MaskBrushTool mask_brush;
  tools::SelectionTool selection_tool;
  tools::SelectionSet hair_selection;  ///< the artist's current hair selection (not in the document)
  struct SelectionCache {
    std::uint64_t version = 0;
    const Strands* strands = nullptr;
    styling::Mask mask;
    std::size_t count = 0;
    std::string error;
  } selection_cache;
  tools::NavigationController navigation;
  std::array<tools::View2DController, 3> view2d_controls;
  std::array<tools::View2D, 3> view2d;
  std::array<bool, 3> view2d_fitted{false, false, false};
  std::array<PhotoLayer, 3> photos;
  std::array<ComposedView, 3> composed;
  std::map<std::string, std::vector<std::vector<glm::dvec2>>> silhouettes;
  tools::OrbitCamera camera;
  bool camera_framed = false;
  std::optional<Slot> maximised;
  std::optional<Slot> mouse_owner;  ///< the view a drag started in keeps the mouse
  Rect view_rects[kSlotCount];
  bool show_field = false, show_surfaces = true, show_curves = true, show_voxels = false;
  bool show_surfaces_3d = false;
  bool show_free_cells = false;  ///< voxels: also the free (unknown) and removed cells  ///< guide surfaces over the shaded hair (off: they hide it)
  bool show_silhouette = true;
  bool show_mask = true;  ///< the hair-mask overlay over the photos while the Mask tool is active

  // 3D view rendering
  std::shared_ptr<const head::MeshArrays> head_mesh;
  const void* head_source = nullptr;
  std::shared_ptr<const Strands> shown_strands;
  /// Bounds of head and shown strands (frame all), kept with them: not recomputed per frame.
  glm::dvec3 scene_lo{1e30}, scene_hi{-1e30};
  render::LodOrder lod_order;  ///< of shown_strands, for the photo views' thinned hair
  std::uint64_t next_request = 1;
  /// The 3D view's preview pass (the full-quality renderer is `renderer`), frame_choice.h.
  std::unique_ptr<RenderService> previewer;
  FrameChoice frame_choice;
  std::string view_scene_text;        ///< hair, head and look of the 3D view, as text
  std::uint64_t view_scene_version = 0;  ///< raised when view_scene_text changes
  struct FrameRequest {
    FrameKind kind = FrameKind::Preview;
    FrameKey key;
    tools::OrbitCamera camera;
    std::uint64_t revision = 0;  ///< of the snapshot whose hair it draws
  };
  std::map<std::uint64_t, FrameRequest> request_info;  ///< 3D view request id -> what it draws
  render::Image view3d_image;          ///< the shown frame
  tools::OrbitCamera view3d_camera;    ///< its camera (the overlays are drawn with it)
  std::uint64_t view3d_revision = 0;
  ComposedView view3d;
  render::RenderSettings render_settings;  ///< full-quality settings (project lights, colour)
  bool first_frame_reported = false, first_full_frame_reported = false;
  int orbit_frames = 0;  ///< previews shown during the current camera move
  double orbit_render_ms = 0;
  std::chrono::steady_clock::time_point orbit_started, orbit_last;  ///< its first and last
  std::chrono::steady_clock::time_point started = std::chrono::steady_clock::now();
  std::optional<PendingLatency> latency;

  // Hair over the photos (a second renderer thread, below the 3D view in priority)
  std::unique_ptr<RenderService> photo_renderer;
  std::shared_ptr<render::ValidationLog> photo_render_log = std::make_shared<render::ValidationLog>();
  bool show_photo_hair = true;
  float photo_hair_opacity = 0.7f;
  struct PhotoHair {
    std::string requested_key;  ///< view framing, size and hair of the last request
    std::uint64_t requested_id = 0;
    render::Image image;        ///< the latest finished render (any size: scaled when blended)
    std::uint64_t image_id = 0;
  };
  std::array<PhotoHair, 3> photo_hair;
  std::map<std::uint64_t, int> photo_request_slot;  ///< request id -> slot

  // UI state
  struct CursorCache {  ///< the 3D readout's last ray cast (redone when cursor or camera move)
    glm::dvec2 px{-1.0};
    const void* mesh = nullptr;
    tools::OrbitCamera camera;
    std::optional<glm::dvec3> hit;
  } cursor_cache;
  /// Where the status line came from: a pipeline error clears when an update succeeds, an edit's
  /// error when the next edit succeeds, a note after kStatusSeconds.
  enum class StatusSource { Note, EditError, PipelineError } status_source = StatusSource::Note;
  double status_time = 0;
  static constexpr double kStatusSeconds = 8.0;
  int open_step = -1;              ///< a step whose tree node opens next frame (just added)
  std::string pending_step_tool;   ///< the tool waiting for "No hair selected"'s answer
  std::map<std::string, std::string> anchors;
  std::string last_anchors;
  std::string status_text;
  bool status_error = false;
  bool quit_requested = false, quit_confirmed = false;
  bool show_quit_prompt = false;
  std::optional<std::pair<Slot, std::filesystem::path>> screenshot_request;
  std::vector<std::pair<ImVec2, std::string>> drops;
  std::string last_tool_buttons;  ///< the tool radio buttons' rectangles as last logged
  std::vector<RawEvent> raw_events;  ///< this frame's input, in order  ///< dropped files at window coordinates
  Browser browser;
};

/// Seconds on a monotonic clock (navigation's `moving` window).
double now_seconds();

}  // namespace coif::app
