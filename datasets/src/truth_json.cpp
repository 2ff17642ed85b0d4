#include "airground/datasets/truth_json.h"

#include <cstdint>
#include <limits>

namespace airground::datasets {

using nlohmann::json;

json toJson(const vpHomogeneousMatrix& M) {
  json a = json::array();
  for (unsigned r = 0; r < 4; ++r)
    for (unsigned c = 0; c < 4; ++c) a.push_back(M[r][c]);
  return a;
}

json toJson(const FrameTruth& truth) {
  json j;
  j["iTc"] = toJson(truth.iTc);
  j["conditions"] = {{"blur_sigma_px", truth.conditions.blur_sigma_px},
                     {"noise_sigma", truth.conditions.noise_sigma},
                     {"motion_blur_px", truth.conditions.motion_blur_px},
                     {"illumination_gradient", truth.conditions.illumination_gradient}};
  json markers = json::array();
  for (const MarkerTruth& m : truth.markers) {
    json corners = json::array();
    for (const vpImagePoint& p : m.corners) corners.push_back({p.get_u(), p.get_v()});
    markers.push_back({{"id", m.id},
                       {"dictionary", m.dictionary},
                       {"side_m", m.side_m},
                       {"corners", corners},
                       {"cTm", toJson(m.cTm)},
                       {"iTm", toJson(m.iTm)},
                       {"fully_visible", m.fully_visible},
                       {"occluded_fraction", m.occluded_fraction},
                       {"perturbations", m.perturbations}});
  }
  j["markers"] = markers;
  return j;
}

Result<vpHomogeneousMatrix> matrixFromJson(const json& j, const std::string& field) {
  if (!j.is_array() || j.size() != 16)
    return makeError("field '" + field + "': expected 16 numbers (4×4, row-major)");
  vpHomogeneousMatrix M;
  for (unsigned k = 0; k < 16; ++k) {
    if (!j[k].is_number()) return makeError("field '" + field + "': element " + std::to_string(k) + " is not a number");
    M[k / 4][k % 4] = j[k].get<double>();  // element-wise: exact, no re-orthonormalisation
  }
  return M;
}

namespace {

Result<double> number(const json& j, const char* key, const std::string& where) {
  if (!j.contains(key) || !j[key].is_number())
    return makeError("field '" + where + key + "': missing or not a number");
  return j[key].get<double>();
}

}  // namespace

Result<FrameTruth> frameTruthFromJson(const json& j) {
  if (!j.is_object()) return makeError("not a JSON object");
  FrameTruth t;
  if (!j.contains("iTc")) return makeError("field 'iTc': missing");
  auto iTc = matrixFromJson(j["iTc"], "iTc");
  if (!iTc) return iTc.error();
  t.iTc = *iTc;
  if (j.contains("conditions")) {
    const json& c = j["conditions"];
    if (!c.is_object()) return makeError("field 'conditions': not an object");
    for (auto [key, dst] : {std::pair<const char*, double*>{"blur_sigma_px", &t.conditions.blur_sigma_px},
                            {"noise_sigma", &t.conditions.noise_sigma},
                            {"motion_blur_px", &t.conditions.motion_blur_px},
                            {"illumination_gradient", &t.conditions.illumination_gradient}}) {
      if (!c.contains(key)) continue;
      auto v = number(c, key, "conditions.");
      if (!v) return v.error();
      *dst = *v;
    }
  }
  if (!j.contains("markers") || !j["markers"].is_array())
    return makeError("field 'markers': missing or not an array");
  for (std::size_t k = 0; k < j["markers"].size(); ++k) {
    const json& m = j["markers"][k];
    const std::string where = "markers[" + std::to_string(k) + "].";
    if (!m.is_object()) return makeError("field 'markers[" + std::to_string(k) + "]': not an object");
    MarkerTruth mt;
    if (!m.contains("id") || !m["id"].is_number_integer())
      return makeError("field '" + where + "id': missing or not an integer");
    // Read wide: get<int>() would wrap 4294967298 to 2.
    const bool is_unsigned = m["id"].is_number_unsigned();
    const std::int64_t id = is_unsigned ? -1 : m["id"].get<std::int64_t>();
    if (is_unsigned ? m["id"].get<std::uint64_t>() > std::uint64_t(std::numeric_limits<int>::max())
                    : id < 0 || id > std::numeric_limits<int>::max())
      return makeError("field '" + where + "id': must be an integer from 0 to " +
                       std::to_string(std::numeric_limits<int>::max()) + " (got " + m["id"].dump() + ")");
    mt.id = static_cast<int>(is_unsigned ? m["id"].get<std::uint64_t>() : static_cast<std::uint64_t>(id));
    if (m.contains("dictionary")) {
      if (!m["dictionary"].is_string()) return makeError("field '" + where + "dictionary': not a string");
      mt.dictionary = m["dictionary"].get<std::string>();
    }
    auto side = number(m, "side_m", where);
    if (!side) return side.error();
    mt.side_m = *side;
    const json* corners = m.contains("corners") ? &m["corners"] : nullptr;
    if (!corners || !corners->is_array() || corners->size() != 4)
      return makeError("field '" + where + "corners': expected 4 [u, v] pairs");
    for (int c = 0; c < 4; ++c) {
      const json& p = (*corners)[c];
      if (!p.is_array() || p.size() != 2 || !p[0].is_number() || !p[1].is_number())
        return makeError("field '" + where + "corners[" + std::to_string(c) + "]': expected [u, v]");
      mt.corners[c].set_uv(p[0].get<double>(), p[1].get<double>());
    }
    for (auto [key, dst] : {std::pair<const char*, vpHomogeneousMatrix*>{"cTm", &mt.cTm}, {"iTm", &mt.iTm}}) {
      if (!m.contains(key)) return makeError("field '" + where + key + "': missing");
      auto M = matrixFromJson(m[key], where + key);
      if (!M) return M.error();
      *dst = *M;
    }
    if (m.contains("fully_visible")) {
      if (!m["fully_visible"].is_boolean()) return makeError("field '" + where + "fully_visible': not a boolean");
      mt.fully_visible = m["fully_visible"].get<bool>();
    }
    if (m.contains("occluded_fraction")) {
      auto v = number(m, "occluded_fraction", where);
      if (!v) return v.error();
      mt.occluded_fraction = *v;
    }
    if (m.contains("perturbations")) {
      const json& p = m["perturbations"];
      if (!p.is_array()) return makeError("field '" + where + "perturbations': not an array");
      for (const json& s : p) {
        if (!s.is_string()) return makeError("field '" + where + "perturbations': not all strings");
        mt.perturbations.push_back(s.get<std::string>());
      }
    }
    t.markers.push_back(std::move(mt));
  }
  return t;
}

}  // namespace airground::datasets
