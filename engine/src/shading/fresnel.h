// Reflectance of a smooth dielectric interface: the Fresnel equations (Born & Wolf, "Principles of
// Optics", §1.5.2 "Fresnel formulae"; pbrt 3rd ed. §8.2.1 "Fresnel Reflectance"). Unpolarised
// light is the equal mix of the s- and p-polarised waves, so its reflectance is their mean.
#pragma once

#include <algorithm>
#include <cmath>

namespace kdtrace {

struct FresnelReflectance {
  float s = 1.0f;  ///< perpendicular (s) polarisation
  float p = 1.0f;  ///< parallel (p) polarisation
  float unpolarised() const { return 0.5f * (s + p); }
};

/// At an interface with relative index eta = n_from / n_to, for the cosine `cosI` of the angle
/// between the incident ray and the normal (on the incident side): R_s, R_p. With
/// η = eta, sin θ_t = η sin θ_i:
///   R_s = ((η cos θ_i − cos θ_t) / (η cos θ_i + cos θ_t))²,
///   R_p = ((η cos θ_t − cos θ_i) / (η cos θ_t + cos θ_i))².
/// Total internal reflection (sin θ_t ≥ 1): both 1.
inline FresnelReflectance fresnelDielectric(float cosI, float eta) {
  cosI = std::clamp(cosI, 0.0f, 1.0f);
  const float sin2T = eta * eta * (1.0f - cosI * cosI);
  if (sin2T >= 1.0f) return {1.0f, 1.0f};
  const float cosT = std::sqrt(1.0f - sin2T);
  const float rs = (eta * cosI - cosT) / (eta * cosI + cosT);
  const float rp = (eta * cosT - cosI) / (eta * cosT + cosI);
  return {rs * rs, rp * rp};
}

}  // namespace kdtrace
