#include "app.h"

#include <algorithm>
#include <thread>

#include <GLFW/glfw3.h>
#include <fmt/format.h>
#include <imgui_internal.h>  // ClearActiveID: Escape leaves a text field

#include "app_state.h"
#include "coif/core/log.h"
#include "coif/pipeline/strand_accounting.h"
#include "coif/imaging/image.h"
#include "coif/project/project_io.h"
#include "coif/render/image_io.h"
#include "coif/session/export.h"
#include "coif/session/file_dialog.h"

namespace coif::app {

const char* slot_name(Slot s) {
  switch (s) {
    case Slot::Front: return "Front";
    case Slot::Side: return "Side";
    case Slot::Back: return "Back";
    case Slot::Perspective: return "3D";
  }
  return "?";
}

double now_seconds() {
  using namespace std::chrono;
  return duration<double>(steady_clock::now().time_since_epoch()).count();
}

namespace {

App* g_app = nullptr;  // for GLFW's C callbacks (one window per process)

void on_drop(GLFWwindow* w, int count, const char** paths) {
  if (!g_app) return;
  double x = 0, y = 0;
  glfwGetCursorPos(w, &x, &y);
  for (int i = 0; i < count; ++i) g_app->drops.emplace_back(ImVec2(float(x), float(y)), paths[i]);
}

void on_key(GLFWwindow*, int key, int, int action, int mods) {
  if (g_app && action != GLFW_RELEASE) g_app->raw_events.push_back({RawEvent::Key, key, action, mods, {}, 0});
}

void on_button(GLFWwindow* w, int button, int action, int mods) {
  if (!g_app) return;
  double x = 0, y = 0;
  glfwGetCursorPos(w, &x, &y);
  g_app->raw_events.push_back({RawEvent::Button, button, action, mods, ImVec2(float(x), float(y)), 0});
}

void on_scroll(GLFWwindow* w, double, double dy) {
  if (!g_app) return;
  double x = 0, y = 0;
  glfwGetCursorPos(w, &x, &y);
  g_app->raw_events.push_back({RawEvent::Scroll, 0, 0, 0, ImVec2(float(x), float(y)), float(dy)});
}

}  // namespace

bool pressed(const std::vector<RawEvent>& events, int key, int mods, bool repeat) {
  const int relevant = GLFW_MOD_SHIFT | GLFW_MOD_CONTROL | GLFW_MOD_ALT;
  return std::any_of(events.begin(), events.end(), [&](const RawEvent& e) {
    return e.kind == RawEvent::Key && e.code == key && (e.mods & relevant) == mods &&
           (e.action == GLFW_PRESS || (repeat && e.action == GLFW_REPEAT));
  });
}

App::App(const AppOptions& o) : options(o), worker([&] {
  pipeline::PipelineOptions p;
  p.strand_count = o.preview_strands;
  return p;
}()) {}

project::ViewSide App::slot_side(Slot slot) const {
  switch (slot) {
    case Slot::Front: return project::ViewSide::Front;
    case Slot::Back: return project::ViewSide::Back;
    default: return project::ViewSide::Left;
  }
}

int App::doc_view(Slot slot) const {
  const auto& views = session.document().views;
  for (std::size_t i = 0; i < views.size(); ++i) {
    const project::ViewSide s = views[i].side;
    const bool match = slot == Slot::Front ? s == project::ViewSide::Front
                     : slot == Slot::Back  ? s == project::ViewSide::Back
                     : slot == Slot::Side  ? (s == project::ViewSide::Left || s == project::ViewSide::Right ||
                                              s == project::ViewSide::Other)
                                           : false;
    if (match) return int(i);
  }
  return -1;
}

void App::status(std::string text, bool error) {
  if (error) log::error("{}", text);
  else log::info("{}", text);
  status_text = std::move(text);
  status_error = error;
  status_source = error ? StatusSource::EditError : StatusSource::Note;
  status_time = now_seconds();
}

void App::expire_status() {
  // The line says what holds now: a note fades, an error stays until what it reports is gone.
  const bool expired = status_source == StatusSource::Note && now_seconds() - status_time > kStatusSeconds;
  const bool fixed = status_source == StatusSource::PipelineError && snapshot &&
                     snapshot->outcome == session::UpdateOutcome::Done && snapshot->revision == session.revision();
  if (!status_text.empty() && (expired || fixed)) {
    status_text.clear();
    status_error = false;
    status_source = StatusSource::Note;
  }
}

void App::apply(project::Command command, bool seal) {
  if (Status s = session.apply(std::move(command)); !s) status(s.error().message, true);
  else if (status_source == StatusSource::EditError) status_text.clear(), status_error = false;
  if (seal) session.seal();
}

void App::apply_all(std::vector<project::Command> commands) {
  for (auto& c : commands) {
    if (Status s = session.apply(std::move(c)); !s) {
      status(s.error().message, true);
      return;
    }
  }
}

void App::undo() {
  if (!session.can_undo()) return status("nothing to undo");
  const std::string label = session.undo_label();
  session.undo();
  strokes.finish();
  status("undid: " + label);
}

void App::redo() {
  if (!session.can_redo()) return status("nothing to redo");
  const std::string label = session.redo_label();
  session.redo();
  status("redid: " + label);
}

bool App::open_project(const std::filesystem::path& path) {
  if (Status s = session.open(path); !s) {
    status(s.error().message, true);
    return false;
  }
  strokes = tools::StrokeTool();
  view2d_fitted = {false, false, false};
  camera_framed = false;
  photos = {};
  recovery_offer = session::find_recovery(session.path());
  status(fmt::format("opened {}", path.string()));
  return true;
}

bool App::save() {
  if (!session.path()) {
    ask_path("Save project as", true, {".coif"}, [this](const std::filesystem::path& p) { save_as(p); });
    return false;
  }
  if (Status s = session.save(); !s) {
    status(s.error().message, true);
    return false;
  }
  autosave.discard(session);
  status(fmt::format("saved {}", session.path()->string()));
  return true;
}

void App::save_as(const std::filesystem::path& path) {
  const std::filesystem::path p = session::with_default_extension(path, ".coif");
  if (Status s = session.save_as(p); !s) return status(s.error().message, true);
  autosave.discard(session);
  status(fmt::format("saved {}", p.string()));
}

void App::export_to(const std::filesystem::path& path) {
  if (!snapshot || !snapshot->strands) return status("nothing to export yet: the hair has not been grown", true);
  if (Status s = session::export_snapshot(*snapshot, path); !s) return status(s.error().message, true);
  status(fmt::format("exported {} strands to {}", snapshot->strands->strand_count(), path.string()));
}

void App::set_maximised(std::optional<Slot> slot) {
  if (slot == maximised) return;
  maximised = slot;
  // Every view changes size: each frames the head again (as on open), not the region that
  // happened to be at the old size's centre.
  view2d_fitted = {false, false, false};
  camera_framed = false;
}

void App::screenshot_view(Slot slot, const std::filesystem::path& path) {
  screenshot_request = std::make_pair(slot, session::with_default_extension(path, ".png"));
}

void App::connect_selected() {
  auto cmd = strokes.connect_selected(session.document());
  if (!cmd) return status(cmd.error().message, true);
  apply(std::move(*cmd), true);
  strokes.clear_selection();
  status("connected the selected strokes into a guide surface");
}

void App::set_photo(Slot slot, const std::filesystem::path& photo) {
  if (slot == Slot::Perspective) return status("drop photos on the front, side or back view", true);
  std::filesystem::path p = photo;
  // Relative to the project's folder when it is inside it (the file stays portable).
  // An untitled document's paths are relative to the working directory (Save As rebases them).
  std::error_code ec;
  const std::filesystem::path base = session.document().base_dir.empty()
                                         ? std::filesystem::current_path(ec)
                                         : session.document().base_dir;
  if (!base.empty()) {
    const auto rel = std::filesystem::relative(photo, base, ec);
    if (!ec && !rel.empty() && rel.native().rfind("..", 0) != 0) p = rel;
  }
  // Read it first: a missing or corrupt photo is reported and the document stays as it was.
  auto image = imaging::load_image(photo);
  if (!image) return status(image.error().message, true);
  const int v = doc_view(slot);
  if (v >= 0) {
    apply(project::SetViewPhoto{v, p.string()}, true);
  } else {
    project::View view;
    view.photo = p.string();
    view.side = slot_side(slot);
    // A starting alignment to refine with the Align tool or landmarks: the photo's longer side
    // spans 60 cm (head and shoulders), centred on the head, its top edge above the crown.
    const double longer = std::max(image->width, image->height);
    view.alignment.scale = 60.0 / longer;
    view.alignment.translation = {-0.5 * image->width * view.alignment.scale, 16.0};
    apply(project::AddView{view}, true);
    status(fmt::format("{} is in the {} view: align it with the Align tool or Landmarks", photo.filename().string(),
                       slot_name(slot)));
  }
  view2d_fitted[int(slot)] = false;
  photos[int(slot)] = {};
}

void App::ask_path(const std::string& title, bool save_mode, std::vector<std::string> extensions,
                   std::function<void(const std::filesystem::path&)> on_choose) {
  if (session::has_native_dialog()) {
    session::DialogRequest req;
    req.title = title;
    req.mode = save_mode ? session::DialogMode::Save : session::DialogMode::Open;
    req.start = session.path() ? session.path()->parent_path() : std::filesystem::current_path();
    session::FileFilter f;
    f.name = title;
    for (const auto& e : extensions) f.patterns.push_back("*" + e);
    req.filters = {f, session::all_files_filter()};
    auto r = session::run_file_dialog(req);
    if (!r) return status(r.error().message, true);
    if (*r) on_choose(**r);
    return;
  }
  browser.open = true;
  browser.save = save_mode;
  browser.title = title;
  browser.dir = session.path() ? session.path()->parent_path() : std::filesystem::current_path();
  browser.name.clear();
  browser.extensions = std::move(extensions);
  browser.on_choose = std::move(on_choose);
}

int App::run() {
  // The project first: a bad path or file is bad input (exit 1), display or not.
  if (options.project && !open_project(*options.project)) return 1;
  if (!options.project) recovery_offer = session::find_recovery(std::nullopt);

  WindowOptions wo;
  wo.width = options.width;
  wo.height = options.height;
  wo.validation = options.validation;
  auto w = WindowContext::create(wo);
  if (!w) {
    log::error("{}", w.error().message);
    return 2;
  }
  window = std::move(*w);
  // Our callbacks first: ImGui's backend chains to them.
  g_app = this;
  glfwSetKeyCallback(window->window(), on_key);
  glfwSetMouseButtonCallback(window->window(), on_button);
  glfwSetScrollCallback(window->window(), on_scroll);
  float xs = 1, ys = 1;
  glfwGetWindowContentScale(window->window(), &xs, &ys);
  auto u = UiBackend::create(*window, std::max(1.0f, xs));
  if (!u) {
    log::error("{}", u.error().message);
    return 2;
  }
  ui = std::move(*u);
  glfwSetDropCallback(window->window(), on_drop);

  render::ContextOptions ro;
  ro.validation = options.validation;
  ro.validation_log = std::make_shared<render::ValidationLog>();
  const std::shared_ptr<render::ValidationLog> render_log = ro.validation_log;
  renderer = std::make_unique<RenderService>(ro);
  previewer = std::make_unique<RenderService>(ro, RenderEngine::Preview);  // the 3D view's preview pass


  std::string last_title, last_layout;
  while (true) {
    raw_events.clear();
    // Idle frames wait for input (lavapipe draws on the CPU the renderer needs); busy ones poll.
    // Input wakes the loop at once. Without input: 60 frames a second while the camera moves or
    // a drag is on, 15 while only background work runs (each frame costs the CPU that the
    // pipeline and the renderer share with lavapipe), 4 when idle.
    const bool interactive = navigation.moving(now_seconds()) || mouse_owner.has_value();
    const bool busy = worker.busy() || renderer->busy() || previewer->busy() ||
                      (photo_renderer && photo_renderer->busy());
    glfwWaitEventsTimeout(interactive ? 1.0 / 60.0 : busy ? 1.0 / 15.0 : 0.25);
    if (glfwWindowShouldClose(window->window()) && !quit_requested) {
      glfwSetWindowShouldClose(window->window(), GLFW_FALSE);
      quit_requested = true;
    }
    if (quit_requested) {
      if (!session.is_modified()) quit_confirmed = true;
      else show_quit_prompt = true;
      quit_requested = false;
    }
    if (quit_confirmed) break;

    // The document to the worker whenever it changed; its results back.
    if (session.revision() != submitted_revision) {
      submitted_revision = session.revision();
      worker.submit(session.document(), session.take_dirty(), submitted_revision);
    }
    if (auto latest = worker.latest(); latest && latest != snapshot) {
      snapshot = latest;
      // The build's summary (where the strands went, each loss with its reason) in the status.
      if (snapshot->outcome == session::UpdateOutcome::Done && snapshot->strands)
        status(pipeline::describe_strands(pipeline::account_strands(
            snapshot->reports, session.document().parameters.growth.strand_count)));
      if (snapshot->outcome == session::UpdateOutcome::Failed) {
        status(snapshot->status.error().message, true);
        status_source = StatusSource::PipelineError;
      }
    }
    if (auto wrote = autosave.tick(session, session::WallClock::now()); !wrote)
      status(wrote.error().message, true);

    expire_status();
    ui->new_frame();
    ImGuiIO& io = ImGui::GetIO();
    // Escape leaves a text field (its shortcuts work again); ImGui alone keeps the focus.
    if (io.WantTextInput && pressed(raw_events, GLFW_KEY_ESCAPE, 0)) {
      ImGui::ClearActiveID();
      ImGui::SetWindowFocus(nullptr);
    }
    const float menu_h = ImGui::GetFrameHeight();
    const float status_h = ImGui::GetFrameHeight() + 4;
    const float panel_w = std::min(360.0f * std::max(1.0f, xs), io.DisplaySize.x * 0.4f);
    const Rect views_area{{0, menu_h}, {io.DisplaySize.x - panel_w, io.DisplaySize.y - status_h}};
    const Rect panel_area{{io.DisplaySize.x - panel_w, menu_h}, {io.DisplaySize.x, io.DisplaySize.y - status_h}};
    const Rect status_area{{0, io.DisplaySize.y - status_h}, io.DisplaySize};
    // Layout: 2x2 (front, side / back, 3D) or one maximised view.
    const float hw = views_area.width() / 2, hh = views_area.height() / 2;
    for (int s = 0; s < kSlotCount; ++s) {
      if (maximised) {
        view_rects[s] = Slot(s) == *maximised ? views_area : Rect{};
        continue;
      }
      const float x0 = views_area.min.x + (s % 2) * hw, y0 = views_area.min.y + (s / 2) * hh;
      view_rects[s] = Rect{{x0 + 1, y0 + 1}, {x0 + hw - 1, y0 + hh - 1}};
    }

    // Logged when it changes: where each view is (the end-to-end test aims its clicks by it).
    std::string layout;
    for (int s = 0; s < kSlotCount; ++s)
      layout += fmt::format(" {} {:.0f} {:.0f} {:.0f} {:.0f}", slot_name(Slot(s)), view_rects[s].min.x,
                            view_rects[s].min.y, view_rects[s].width(), view_rects[s].height());
    if (layout != last_layout) {
      log::info("layout:{}", layout);
      last_layout = layout;
    }

    draw_menu_bar();
    draw_panel(panel_area);
    draw_status_bar(status_area);
    draw_popups();
    draw_browser();

    take_photo_hair();
    // The views: their pixels go to the swapchain, their overlays to the background draw list.
    std::vector<ViewPixels> pixels;
    ImDrawList* dl = ImGui::GetBackgroundDrawList();
    const ImVec2 fb = io.DisplayFramebufferScale;
    for (int s = 0; s < kSlotCount; ++s) {
      const Rect& r = view_rects[s];
      if (r.width() < 8 || r.height() < 8) continue;
      const ComposedView& cv = Slot(s) == Slot::Perspective ? view3d_pixels(r, fb)
                                                             : compose_photo_view(Slot(s), r, fb);
      if (!cv.rgba.empty())
        pixels.push_back({int(r.min.x * fb.x), int(r.min.y * fb.y), cv.width, cv.height, cv.rgba});
      dl->PushClipRect(r.min, r.max, true);
      if (Slot(s) == Slot::Perspective) draw_view3d_overlays(r, dl);
      else draw_photo_overlays(Slot(s), r, dl);
      draw_feedback(Slot(s), r, dl);  // view_feedback.cpp
      dl->PopClipRect();
      const bool hot = mouse_owner ? *mouse_owner == Slot(s) : r.contains(io.MousePos);
      dl->AddRect(r.min, r.max, hot ? IM_COL32(230, 160, 60, 255) : IM_COL32(70, 70, 80, 255));
      dl->AddText(ImVec2(r.min.x + 6, r.min.y + 4), IM_COL32(220, 220, 230, 255), slot_name(Slot(s)));
    }

    // Input to the view under the mouse (or the one a drag started in), unless the UI has it.
    if (!io.WantCaptureMouse || mouse_owner) {
      std::optional<Slot> target = mouse_owner;
      if (!target)
        for (int s = 0; s < kSlotCount; ++s)
          if (view_rects[s].contains(io.MousePos)) target = Slot(s);
      if (target) {
        if (*target == Slot::Perspective) view3d_input(view_rects[int(*target)]);
        else photo_view_input(*target, view_rects[int(*target)]);
        const bool any_down = io.MouseDown[0] || io.MouseDown[1] || io.MouseDown[2];
        mouse_owner = any_down ? target : std::nullopt;
      }
    }
    for (const auto& [pos, path] : drops) {
      bool placed = false;
      for (int s = 0; s < 3; ++s)
        if (view_rects[s].contains(pos)) {
          set_photo(Slot(s), path);
          placed = true;
        }
      if (!placed) status(fmt::format("drop {} on the front, side or back view", path), true);
    }
    drops.clear();

    // Global shortcuts (not while typing in a text field).
    if (!io.WantTextInput) {
      const auto& ev = raw_events;
      const int C = GLFW_MOD_CONTROL, S = GLFW_MOD_SHIFT;
      if (pressed(ev, GLFW_KEY_Z, C, true)) undo();
      if (pressed(ev, GLFW_KEY_Z, C | S, true) || pressed(ev, GLFW_KEY_Y, C, true)) redo();
      if (pressed(ev, GLFW_KEY_S, C)) save();
      if (pressed(ev, GLFW_KEY_S, C | S))
        ask_path("Save project as", true, {".coif"}, [this](const auto& p) { save_as(p); });
      if (pressed(ev, GLFW_KEY_O, C))
        ask_path("Open project", false, {".coif"}, [this](const auto& p) { open_project(p); });
      if (pressed(ev, GLFW_KEY_E, C))
        ask_path("Export hair", true, {".glb", ".gltf", ".hair", ".data", ".usda"},
                 [this](const auto& p) { export_to(p); });
      if (pressed(ev, GLFW_KEY_Q, C)) quit_requested = true;
      if (tool == ToolMode::Sketch && pressed(ev, GLFW_KEY_C, 0)) connect_selected();
      if ((tool == ToolMode::Sketch || tool == ToolMode::Align) && pressed(ev, GLFW_KEY_G, 0))
        worker.submit(session.document(), project::stage_bit(project::Stage::Growth), session.revision());
      if (pressed(ev, GLFW_KEY_SPACE, C)) {
        std::optional<Slot> hovered;
        for (int s = 0; s < kSlotCount; ++s)
          if (view_rects[s].contains(io.MousePos)) hovered = Slot(s);
        set_maximised(maximised ? std::nullopt : hovered);
      }
    }
    ui->end_frame();

    Readback rb;
    Readback* want = nullptr;
    if (screenshot_request) {
      const Rect& r = view_rects[int(screenshot_request->first)];
      rb = Readback{int(r.min.x * fb.x), int(r.min.y * fb.y), int(r.width() * fb.x), int(r.height() * fb.y), {}};
      want = &rb;
    }
    auto drawn = window->draw_frame(pixels, [&](VkCommandBuffer cmd) { ui->record(cmd); }, want);
    if (!drawn) {
      log::error("{}", drawn.error().message);
      return 2;
    }
    if (want && *drawn) {
      render::Image img;
      img.width = std::uint32_t(rb.width);
      img.height = std::uint32_t(rb.height);
      img.rgba = std::move(rb.rgba);
      const auto path = screenshot_request->second;
      if (Status s = render::write_png(img, path); !s) status(s.error().message, true);
      else status(fmt::format("wrote {}", path.string()));
      screenshot_request.reset();
    }

    // The title tells the state (the end-to-end test reads it with xdotool).
    const session::WorkerProgress wp = worker.progress();
    std::string state = wp.busy ? fmt::format("updating {} {:.0f}%", wp.stage, 100 * wp.fraction)
                      : renderer->busy() || previewer->busy() || (photo_renderer && photo_renderer->busy()) ? std::string("rendering")
                      : snapshot && snapshot->outcome == session::UpdateOutcome::Failed ? std::string("error")
                      : std::string("ready");
    const std::string title = fmt::format("Coif - {} - {}", session.title(), state);
    if (title != last_title) {
      glfwSetWindowTitle(window->window(), title.c_str());
      last_title = title;
    }
    if (options.exit_after_first_frame && first_frame_reported) break;
  }

  worker.cancel();
  renderer->wait_idle();
  previewer->wait_idle();
  if (photo_renderer) photo_renderer->wait_idle();
  if (!session.is_modified()) autosave.discard(session);
  window->wait_idle();
  // Counted after the devices are destroyed: leaked objects are reported there.
  const std::shared_ptr<render::ValidationLog> window_log = window->validation_log();
  ui.reset();
  renderer.reset();
  photo_renderer.reset();
  window.reset();
  g_app = nullptr;
  const int messages = window_log->count() + render_log->count() + photo_render_log->count();
  if (options.validation) {
    log::info("validation layer: {} message(s)", messages);
    if (messages > 0) return 2;
  }
  return 0;
}

int run_app(const AppOptions& options) {
  App app(options);
  return app.run();
}

}  // namespace coif::app
