#include "keyframes/methods.hpp"

#include <stdexcept>

#include "keyframes/frame_sets.hpp"

namespace mocapkf::keyframes {

namespace {

template <class T>
nlohmann::json json_of(const T& value) {
  return nlohmann::json(value);
}
template <class T>
nlohmann::json json_of(const std::optional<T>& value) {
  return value ? nlohmann::json(*value) : nlohmann::json(nullptr);
}

template <class T>
constexpr bool is_optional = false;
template <class T>
constexpr bool is_optional<std::optional<T>> = true;

// Calls f(std::type_identity<M>{}) for the method called `id`; invalid_argument if none is.
template <class F>
void with_method(std::string_view id, F&& f) {
  bool found = false;
  Methods::for_each([&]<class M>(std::type_identity<M> m) {
    if (!found && M::info.id == id) {
      found = true;
      f(m);
    }
  });
  if (!found) find_method(id);  // throws, naming the known methods
}

template <class M>
void check_runnable_as(const Params& params) {
  const auto& settings = params.of<M>();
  settings.validate();
  M::Settings::fields(settings, [](auto field) {
    if constexpr (is_optional<std::remove_cvref_t<decltype(field.value)>>)
      if (!field.value)
        throw std::invalid_argument("method '" + std::string(M::info.id) + "' needs " +
                                    (field.flag.empty() ? std::string(field.key) : "--" + std::string(field.flag)) +
                                    " (" + std::string(field.help) + ")");
  });
}

}  // namespace

const std::vector<MethodInfo>& method_infos() {
  static const std::vector<MethodInfo> infos = [] {
    std::vector<MethodInfo> out;
    Methods::for_each([&]<class M>(std::type_identity<M>) { out.push_back(M::info); });
    return out;
  }();
  return infos;
}

std::string method_list() {
  std::string out;
  for (const MethodInfo& m : method_infos()) out += (out.empty() ? "" : ", ") + std::string(m.id);
  return out;
}

const MethodInfo& find_method(std::string_view id) {
  for (const MethodInfo& m : method_infos())
    if (m.id == id) return m;
  throw std::invalid_argument("unknown key-frame method '" + std::string(id) + "' (known: " + method_list() + ")");
}

const MethodInfo* lookup_method(std::string_view id) {
  for (const MethodInfo& m : method_infos())
    if (m.id == id) return &m;
  return nullptr;
}

std::string_view to_string(Role role) {
  switch (role) {
    case Role::Paper: return "paper";
    case Role::Baseline: return "baseline";
    case Role::Ours: return "ours";
    case Role::Bound: return "bound";
  }
  return "ours";
}

std::size_t method_rank(std::string_view id) {
  const std::vector<MethodInfo>& infos = method_infos();
  std::size_t i = 0;
  while (i < infos.size() && infos[i].id != id) ++i;
  return i;
}

std::string_view role_label(std::string_view id) {
  const MethodInfo* m = lookup_method(id);
  return m ? to_string(m->role) : std::string_view("unknown");
}

eval::Interpolation interpolation_for(std::string_view id, const Params& params) {
  return params.interpolation.value_or(find_method(id).interpolation);
}

void validate_settings(const Params& params) {
  Methods::for_each([&]<class M>(std::type_identity<M>) { params.of<M>().validate(); });
}

void check_runnable(std::string_view id, const Params& params) {
  with_method(id, [&]<class M>(std::type_identity<M>) { check_runnable_as<M>(params); });
}

std::vector<int> select(std::string_view id, const SelectionInput& input, const Params& params) {
  std::vector<int> keys;
  with_method(id, [&]<class M>(std::type_identity<M>) {
    check_runnable_as<M>(params);
    const std::string name(M::info.id);
    const int frames = input.clip.frames();
    if (frames < 1) throw std::invalid_argument(name + ": the clip has no frames");
    if (input.positions.rows() != frames)
      throw std::invalid_argument(name + ": joint positions have " + std::to_string(input.positions.rows()) +
                                  " frames for a clip of " + std::to_string(frames));
    Request request{M::info.k == KUse::None ? std::nullopt : params.k,
                    params.interpolation.value_or(M::info.interpolation)};
    if (M::info.k == KUse::Required && !request.k)
      throw std::invalid_argument("method '" + name + "' needs a number of key frames (k)");
    if (request.k && *request.k < 2)
      throw std::invalid_argument("method '" + name + "': k must be at least 2 (first and last frame), got " +
                                  std::to_string(*request.k));
    if (frames == 1)
      keys = {0};
    else if (request.k && *request.k >= frames)
      keys = all_frames(frames);
    else
      keys = M::select(input, request, params.of<M>());
  });
  return keys;
}

nlohmann::json parameters_json(std::string_view id, const Params& params) {
  nlohmann::json j = nlohmann::json::object();
  with_method(id, [&]<class M>(std::type_identity<M>) {
    if (M::info.k != KUse::None) j["k"] = json_of(params.k);
    M::Settings::fields(params.of<M>(), [&](auto field) { j[std::string(field.key)] = json_of(field.value); });
  });
  return j;
}

}  // namespace mocapkf::keyframes
