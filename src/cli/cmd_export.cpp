// mocapkf export CLIP --keyframes OUT.bvh | --reconstructed OUT.bvh: an indexed clip's key
// poses, or the clip rebuilt from them, as BVH files other tools import.
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "cli/clip_lookup.hpp"
#include "cli/commands.hpp"
#include "cli/exit_policy.hpp"
#include "cli/gltf_export.hpp"
#include "cli/output_guard.hpp"
#include "cli/text_output.hpp"
#include "db/queries.hpp"
#include "db/sqlite.hpp"
#include "eval/reconstruct.hpp"
#include "io/bvh.hpp"
#include "io/bvh_names.hpp"
#include "source/reopen.hpp"

namespace mocapkf::cli {

namespace fs = std::filesystem;

namespace {

struct ExportOptions {
  std::string db = "mocapkf.sqlite";
  std::string clip;
  std::string method = "amplitude";
  std::optional<std::string> keyframes_out;
  std::optional<std::string> reconstructed_out;
  std::optional<std::string> gltf_out;
  std::optional<std::string> root;
  std::optional<std::string> interp;  // default: the one the index used
  bool json = false;
  bool force = false;
};

// The clip's row of method `o.method`, or nullptr after saying which methods it has.
const db::MethodStats* method_row(const db::ClipDetail& d, const std::string& name) {
  for (const auto& m : d.clip.methods)
    if (m.method == name) return &m;
  std::string have;
  for (const auto& m : d.clip.methods) have += (have.empty() ? "" : ", ") + m.method;
  std::cerr << "mocapkf export: " << d.clip.path << " has no '" << name << "' key frames (indexed: " << have << ")\n";
  return nullptr;
}

// Every output's folder exists and no output replaces a file it must not; false after saying why.
bool outputs_writable(const ExportOptions& o, const source::Source& where) {
  for (const auto& out : {o.keyframes_out, o.reconstructed_out, o.gltf_out}) {
    if (!out) continue;
    const fs::path folder = fs::path(*out).has_parent_path() ? fs::path(*out).parent_path() : fs::path(".");
    if (std::error_code ec; !fs::is_directory(folder, ec)) {
      std::cerr << "mocapkf export: cannot write " << *out << ": no folder " << folder.string() << '\n';
      return false;
    }
    if (const std::string why = output_refusal(*out, where.root, o.force, "the indexed library"); !why.empty()) {
      std::cerr << "mocapkf export: " << why << '\n';
      return false;
    }
  }
  return true;
}

// The stored key frames (analysed frames) as the file's frames, or nullopt when one is outside it.
std::optional<std::vector<int>> key_file_frames(const db::MethodStats& method, const source::Reopened& reopened,
                                                const fs::path& file) {
  const int offset = reopened.first_frame;
  std::vector<int> file_frames;
  for (int f : method.frames) {
    if (f < 0 || f + offset >= reopened.file.frames()) {
      std::cerr << "mocapkf export: key frame " << f << " is outside " << file.string() << " ("
                << reopened.file.frames() << " frames); re-index it\n";
      return std::nullopt;
    }
    file_frames.push_back(f + offset);
  }
  return file_frames;
}

// A BVH name is one unique word: says which joints the written files call differently.
nlohmann::json renamed_joints(const motion::Clip& clip) {
  nlohmann::json renamed = nlohmann::json::array();
  for (const io::RenamedJoint& r : io::bvh_renamed_joints(clip.skeleton)) {
    renamed.push_back({{"joint", r.name}, {"written", r.written}});
    std::cerr << "mocapkf export: joint '" << printable(r.name) << "' is written as '" << printable(r.written)
              << "' (BVH joint names are single unique words)\n";
  }
  return renamed;
}

// --interp, else the interpolation the method's row was measured under.
eval::Interpolation export_interpolation(const ExportOptions& o, const db::MethodStats& method) {
  if (!o.interp) return source::stored_interpolation(method);
  eval::Interpolation interpolation = eval::Interpolation::Linear;
  if (!eval::parse_interpolation(*o.interp, interpolation))
    throw CLI::ValidationError("--interp", "must be linear, slerp, raw or cubic");
  return interpolation;
}

void write_rebuilt(const ExportOptions& o, const db::MethodStats& method, const motion::Clip& analysed,
                   nlohmann::json& report) {
  const eval::Interpolation interpolation = export_interpolation(o, method);
  const std::string interp(eval::to_string(interpolation));
  motion::Clip rebuilt = analysed;
  rebuilt.values = eval::reconstruct(analysed, method.frames, interpolation);
  io::write_bvh_file(rebuilt, *o.reconstructed_out);
  report["reconstructed"] = *o.reconstructed_out;
  report["interp"] = interp;
  if (!o.json)
    std::cerr << "wrote " << *o.reconstructed_out << ": " << rebuilt.frames() << " frames rebuilt by " << interp
              << " interpolation from " << method.frames.size() << " key frames\n";
}

int run_export(const ExportOptions& o) {
  db::IndexReader reader(o.db);
  const std::optional<db::ClipDetail> found = find_one_clip(reader, o.clip, o.db, "export");
  if (!found) return kExitInputFailed;
  const db::ClipDetail& d = *found;
  const db::MethodStats* method = method_row(d, o.method);
  if (!method) return kExitInputFailed;

  // The library folder: --root, else the folder the clip's run indexed.
  const std::optional<fs::path> library = o.root ? std::optional<fs::path>(*o.root) : std::nullopt;
  const source::Source where = source::locate(d, d.run_id ? reader.run_params(*d.run_id) : nlohmann::json(), library);
  if (where.root.empty()) {
    std::cerr << "mocapkf export: the index does not record where " << d.clip.path << " lives; pass --root DIR\n";
    return kExitInputFailed;
  }
  if (!outputs_writable(o, where)) return kExitInputFailed;
  if (where.state == source::SourceState::Changed)
    std::cerr << "mocapkf export: warning: " << where.file.string()
              << (where.asf.empty() ? "" : " or its skeleton " + where.asf.string())
              << " changed since it was indexed; key frames may not fit\n";
  const source::Reopened reopened = source::reopen(d, where);
  const std::optional<std::vector<int>> file_frames = key_file_frames(*method, reopened, where.file);
  if (!file_frames) return kExitInputFailed;

  nlohmann::json report{{"clip", d.clip.path}, {"method", o.method}, {"k", method->frames.size()}};
  report["renamed_joints"] =
      o.keyframes_out || o.reconstructed_out ? renamed_joints(reopened.file) : nlohmann::json::array();
  if (o.keyframes_out) {
    io::BvhWriteOptions write;
    write.frames = &*file_frames;
    io::write_bvh_file(reopened.file, *o.keyframes_out, write);
    report["keyframes"] = *o.keyframes_out;
    if (!o.json)
      std::cerr << "wrote " << *o.keyframes_out << ": " << file_frames->size() << " key poses of " << d.clip.path
                << '\n';
  }
  if (o.reconstructed_out) write_rebuilt(o, *method, reopened.analysed, report);
  if (o.gltf_out)
    report["gltf"] =
        write_gltf(reopened.analysed, method->frames, reopened.first_frame,
                   std::string(eval::to_string(export_interpolation(o, *method))), *o.gltf_out, o.json, "export");
  if (o.json) std::cout << json_text(report) << '\n';
  return kExitOk;
}

}  // namespace

void add_export_command(CLI::App& app, int& exit_code) {
  auto o = std::make_shared<ExportOptions>();
  auto* cmd = app.add_subcommand("export", "Write an indexed clip's key poses, or the clip rebuilt from them, as BVH");
  cmd->add_option("CLIP", o->clip,
                  "The clip's file, its path in the index (or its tail) or CMU trial name, as for 'show'")
      ->required();
  cmd->add_option("--db", o->db, "Index database file")->capture_default_str();
  cmd->add_option("--method,-m", o->method, "Whose key frames")->capture_default_str();
  cmd->add_option("--keyframes", o->keyframes_out, "BVH of the K key poses only (in order; the file's frame time)");
  cmd->add_option("--reconstructed", o->reconstructed_out,
                  "BVH of every analysed frame rebuilt from the key frames by interpolation");
  cmd->add_option("--gltf", o->gltf_out,
                  "Binary glTF 2.0 (.glb): skeleton, skin and one animation holding only the key frames, timed on "
                  "the file's timeline (LINEAR samplers for slerp and linear, CUBICSPLINE with the fitted tangents "
                  "for cubic)");
  cmd->add_option("--interp", o->interp,
                  "linear, slerp, raw or cubic for --reconstructed; linear, slerp or cubic for --gltf (default: "
                  "what the index used)")
      ->check(CLI::IsMember({"linear", "slerp", "raw", "cubic"}));
  cmd->add_option("--root", o->root, "Library folder the index's paths are relative to (default: the one indexed)");
  cmd->add_flag("--json", o->json, "Print what was written as JSON");
  cmd->add_flag("--force", o->force, "Overwrite existing output files (never a file of the indexed library)");
  cmd->footer(
      "Exit codes: 0 written, 1 CLIP matches no clip or several, its file cannot be read, or an output cannot be "
      "written (named on stderr), 2 usage, 4 no usable index.");
  set_command(cmd, exit_code, OnError::InputFailed, [o] {
    if (!o->keyframes_out && !o->reconstructed_out && !o->gltf_out)
      throw CLI::ValidationError("export", "give --keyframes OUT.bvh, --reconstructed OUT.bvh and/or --gltf OUT.glb");
    const std::string shared = shared_output_refusal(
        {{"--keyframes", &o->keyframes_out}, {"--reconstructed", &o->reconstructed_out}, {"--gltf", &o->gltf_out}});
    if (!shared.empty()) throw CLI::ValidationError("export", shared);
    return run_export(*o);
  });
}

}  // namespace mocapkf::cli
