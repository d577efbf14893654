#include "skyleaf/sky/sky_summary.h"

#include "skyleaf/core/error.h"

#include <nlohmann/json.hpp>

#include <cmath>

namespace skyleaf {
namespace {

using json = nlohmann::ordered_json;

const char* timing_name(SunTiming t) {
  switch (t) {
    case SunTiming::kFixed: return "fixed-sun";
    case SunTiming::kInstant: return "instant";
    case SunTiming::kSpan: return "span";
  }
  return "?";
}

json inputs(const SkyConditions& c, const DiscretizeOptions& o) {
  json j;
  j["model"] = c.model.name();
  if (c.model.kind == SkyKind::kCie) j["model_description"] = cie_coefficients(c.model.cie_type).description;
  j["mode"] = c.relative ? "relative" : "absolute";
  j["site"] = {{"latitude_deg", c.site.latitude_deg}, {"longitude_deg", c.site.longitude_deg},
               {"elevation_m", c.site.elevation_m}};
  j["timing"] = timing_name(c.timing);
  switch (c.timing) {
    case SunTiming::kFixed:
      j["sun_zenith_deg"] = rad_to_deg(c.sun_zenith_rad);
      j["sun_azimuth_deg"] = rad_to_deg(c.sun_azimuth_rad);
      break;
    case SunTiming::kInstant: j["at"] = format_utc_time(c.at); break;
    case SunTiming::kSpan:
      j["from"] = format_utc_time(c.from);
      j["to"] = format_utc_time(c.to);
      j["steps"] = c.steps;
      j["time_rule"] = time_rule_name(c.time_rule);
      break;
  }
  if (!c.relative) {
    if (c.dhi_w_m2 || c.dni_w_m2) {
      j["irradiance_source"] = "given";
      j["dhi_w_m2"] = c.dhi_w_m2.value_or(0.0);
      j["dni_w_m2"] = c.dni_w_m2.value_or(0.0);
    } else {
      const BirdAtmosphere& b = c.clear_sky;
      j["irradiance_source"] = "Bird & Hulstrom (1981) clear-sky model";
      j["clear_sky"] = {{"aod_380nm", b.aod_380nm}, {"aod_500nm", b.aod_500nm},
                        {"precipitable_water_cm", b.precipitable_water_cm}, {"ozone_cm", b.ozone_cm},
                        {"asymmetry", b.asymmetry}, {"ground_albedo", b.ground_albedo}};
    }
  }
  j["atmosphere"] = {{"pressure_mbar", c.atmosphere.pressure_mbar > 0.0
                                           ? c.atmosphere.pressure_mbar
                                           : pressure_from_elevation_mbar(c.site.elevation_m)},
                     {"temperature_c", c.atmosphere.temperature_c}};
  j["lights"] = o.lights;
  j["excitance_rule"] = excitance_rule_name(o.rule);
  j["ground"] = ground_rule_name(o.ground);
  j["albedo"] = o.albedo;
  j["sun_merge_deg"] = o.sun_merge_deg;
  j["quadrature_sub_levels"] = o.quadrature_sub_levels;
  return j;
}

json sun_path(const Sky& sky) {
  json j;
  int up = 0;
  double min_zenith = kPi, max_zenith = 0.0;
  const SkyInstant* highest = nullptr;
  const SkyInstant* first = nullptr;
  const SkyInstant* last = nullptr;
  for (const SkyInstant& s : sky.instants) {
    if (s.sun_zenith_rad >= kHalfPi) continue;
    ++up;
    if (!first) first = &s;
    last = &s;
    if (s.sun_zenith_rad < min_zenith) {
      min_zenith = s.sun_zenith_rad;
      highest = &s;
    }
    max_zenith = std::max(max_zenith, s.sun_zenith_rad);
  }
  j["steps"] = sky.instants.size();
  j["steps_sun_up"] = up;
  j["steps_lit"] = sky.budget.steps_lit;
  j["sun_lights"] = sky.budget.sun_lights;
  if (highest) {
    j["min_zenith_deg"] = rad_to_deg(min_zenith);
    j["max_zenith_deg"] = rad_to_deg(max_zenith);
    j["highest_sun_azimuth_deg"] = rad_to_deg(highest->sun_azimuth_rad);
    if (highest->has_time) j["highest_sun_at"] = format_utc_time(highest->time);
    if (first->has_time) j["first_step_sun_up"] = format_utc_time(first->time);
    if (last->has_time) j["last_step_sun_up"] = format_utc_time(last->time);
  }
  return j;
}

json energy(const Sky& sky) {
  const SkyConditions& c = sky.conditions;
  double diffuse = 0.0, direct = 0.0;
  for (const SkyInstant& s : sky.instants) {
    diffuse += s.weight * s.dhi_w_m2;
    direct += s.weight * s.dni_w_m2 * std::max(0.0, std::cos(s.sun_zenith_rad));
  }
  json j;
  j["mean_diffuse_horizontal_w_m2"] = diffuse;
  j["mean_direct_horizontal_w_m2"] = direct;
  j["mean_global_horizontal_w_m2"] = diffuse + direct;
  if (c.timing == SunTiming::kSpan) {
    const double seconds = c.to.unix_seconds - c.from.unix_seconds;
    j["seconds"] = seconds;
    j["diffuse_horizontal_j_m2"] = diffuse * seconds;
    j["direct_horizontal_j_m2"] = direct * seconds;
    j["global_horizontal_j_m2"] = (diffuse + direct) * seconds;
  }
  return j;
}

}  // namespace

std::string sky_summary_json(const Sky& sky) {
  const SkyBudget& b = sky.budget;
  const bool rel = sky.conditions.relative;
  json j;
  j["program"] = "skyleaf";
  j["version"] = skyleaf_version();
  j["inputs"] = inputs(sky.conditions, sky.options);
  j["units"] = {
      {"excitance", rel ? "Lz sr (relative to the zenith radiance Lz = 1)" : "W m-2"},
      {"radiance", rel ? "Lz (relative to the zenith radiance)" : "W m-2 sr-1"},
      {"irradiance", rel ? "Lz sr (relative to the zenith radiance Lz = 1)" : "W m-2"},
      {"energy", "J m-2"},
      {"directions", "unit vectors toward the light, ENU (x east, y north, z up)"}};
  if (sky.options.rule == ExcitanceRule::kPaper)
    j["excitance_note"] = "paper eq. 7 literal: each excitance is the mean corner radiance, not an irradiance";
  j["p"] = b.faces;
  int counts[3] = {0, 0, 0};
  for (const Light& l : sky.lights) ++counts[static_cast<int>(l.kind)];
  j["light_counts"] = {{"sky", counts[0]}, {"sun", counts[1]}, {"ground", counts[2]},
                       {"total", sky.lights.size()}, {"sky_faces_dark", b.faces_dark}};
  j["lights_horizontal_irradiance"] = b.lights_horizontal;
  j["exact_horizontal_irradiance"] = b.exact_horizontal;
  j["relative_difference"] = b.relative_difference;
  j["sun_horizontal_irradiance"] = b.sun_horizontal;
  j["global_horizontal_irradiance"] = b.global_horizontal;
  j["ground_excitance"] = b.ground_excitance;
  j["sun_path"] = sun_path(sky);
  for (const SkyInstant& s : sky.instants)
    if (s.perez)
      j["perez"] = {{"clearness_epsilon", s.perez->clearness}, {"brightness_delta", s.perez->brightness},
                    {"bin", s.perez->bin}, {"a", s.perez->a}, {"b", s.perez->b}, {"c", s.perez->c},
                    {"d", s.perez->d}, {"e", s.perez->e}, {"uniform_fallback", s.perez->uniform_fallback},
                    {"reference", "Perez, Seals & Michalsky 1993, Solar Energy 50(3):235-245, table 1"}};
  if (!rel) j["energy"] = energy(sky);
  const std::string text = j.dump(2);
  SKYLEAF_CHECK_MSG(text.find("null") == std::string::npos, "a non-finite number reached sky.json");
  return text + "\n";
}

std::string sky_inputs_json(const SkyConditions& conditions, const DiscretizeOptions& options) {
  return inputs(conditions, options).dump();
}

}  // namespace skyleaf
