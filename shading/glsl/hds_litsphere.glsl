// The light-space (dynamic) Lit-Sphere (thesis 6.5 - 6.6, Eq. 6.1 - 6.10): light-space normals,
// polar map lookup, specular behavior, highlight shape transforms and offsets on r.
#ifndef HDS_LITSPHERE_GLSL
#define HDS_LITSPHERE_GLSL

#include "hds_math.glsl"
#include "hds_edge.glsl"
#include "hds_lighting.glsl"

const int HDS_ORIENT_LIGHT = 0;    // minimum rotation of the camera view onto the light
const int HDS_ORIENT_TANGENT = 1;  // static tangent frame (dPdu, dPdv)
const int HDS_ORIENT_VIEW = 2;     // classic view-space lit sphere (Sloan et al.), Eq. 6.1

// Below this |a × b| two unit vectors count as parallel for the minimum rotation.
const float HDS_PARALLEL_SIN = 1.0e-12f;

// Orthonormal light space (L_x, L_y, L): z is the brightest direction (r = 0).
struct LightSpaceFrame {
  vec3 x;
  vec3 y;
  vec3 z;
};

// v rotated by the minimum-angle rotation that takes unit a onto unit b (Fig. 6.12). For b = -a
// that rotation is not unique: the half turn about `fallbackAxis` (a unit vector perpendicular to
// a) is used, which is the limit of the minimum rotation along every path of b through -a that
// turns about that axis.
HDS_FN vec3 hdsRotateMinimal(vec3 v, vec3 a, vec3 b, vec3 fallbackAxis) {
  vec3 k = cross(a, b);
  float s = length(k);
  float c = dot(a, b);
  vec3 axis;
  if (s > HDS_PARALLEL_SIN) {
    axis = k / s;
  } else if (c > 0.0f) {
    return v;
  } else {
    axis = fallbackAxis;
    s = 0.0f;
    c = -1.0f;
  }
  // Rodrigues with the angle atan2(s, c), accurate near 0 and near π; its cosine and sine are
  // (c, s) / ||(c, s)|| (no trigonometry per pixel).
  float norm = inversesqrt(s * s + c * c);
  float ca = c * norm;
  return v * ca + cross(axis, v) * (s * norm) + axis * (dot(axis, v) * (1.0f - ca));
}

// Light view of the `light` orientation (6.5.4): the camera frame (Vx, Vy, Vz) turned by the
// minimum rotation from Vz to z. With z = -Vz the half turn about the camera's up axis Vy is used:
// the frame is then continuous for a light orbiting about the up axis through the back, and along
// any other sweep through -Vz it is continuous everywhere except at that one direction.
HDS_FN LightSpaceFrame hdsLightViewFrame(vec3 z, vec3 Vx, vec3 Vy, vec3 Vz) {
  LightSpaceFrame f;
  f.z = z;
  f.x = safeNormalize(hdsRotateMinimal(Vx, Vz, z, Vy), Vx);
  f.y = safeNormalize(cross(f.z, f.x), Vy);
  return f;
}

// Light view of the `tangent` orientation: the static tangent T (dPdu) made perpendicular to z;
// where T is parallel to z the bitangent B takes its place (B × z rotated into x), and where both
// degenerate, any perpendicular vector.
HDS_FN LightSpaceFrame hdsTangentFrame(vec3 z, vec3 T, vec3 B) {
  LightSpaceFrame f;
  f.z = z;
  vec3 fromB = cross(B - dot(B, z) * z, z);
  vec3 anyPerp = abs(z.x) < 0.9f ? cross(vec3(1.0f, 0.0f, 0.0f), z) : cross(vec3(0.0f, 1.0f, 0.0f), z);
  f.x = safeNormalize(T - dot(T, z) * z, safeNormalize(fromB, safeNormalize(anyPerp, vec3(1.0f, 0.0f, 0.0f))));
  f.y = cross(f.z, f.x);
  return f;
}

// The light view turned about z by `roll` radians (§6.5.4: the light view set by hand): x toward
// y for a positive roll, so with the light at the camera the map turns counter-clockwise on
// screen.
HDS_FN LightSpaceFrame hdsRollFrame(LightSpaceFrame f, float roll) {
  float c = cos(roll);
  float s = sin(roll);
  LightSpaceFrame r;
  r.z = f.z;
  r.x = f.x * c + f.y * s;
  r.y = f.y * c - f.x * s;
  return r;
}

// `roll` (radians) turns the light view of the `light` orientation only.
HDS_FN LightSpaceFrame hdsOrientedFrame(int orientation, vec3 z, vec3 Vx, vec3 Vy, vec3 Vz, vec3 T,
                                 vec3 B, float roll) {
  if (orientation == HDS_ORIENT_TANGENT) {
    return hdsTangentFrame(z, T, B);
  }
  return hdsRollFrame(hdsLightViewFrame(z, Vx, Vy, Vz), roll);
}

// Light-space coordinates of a vector (Eq. 6.2).
HDS_FN vec3 hdsToLightSpace(vec3 v, LightSpaceFrame f) {
  return vec3(dot(v, f.x), dot(v, f.y), dot(v, f.z));
}

// Below this squared length of (N_lx, N_ly), N counts as parallel to ±L: θ is then undefined.
const float HDS_POLE_LENGTH2 = 1.0e-12f;

// (r, θ) of Eq. 6.3: r = arccos(N_lz) / π, θ = atan2(N_ly, N_lx). r is evaluated as
// atan2(||(N_lx, N_ly)||, N_lz) / π, the same angle but accurate near 0 and π (arccos of a
// rounded dot product near 1 is off by sqrt(2 ε)). At N = ±L θ is undefined (atan2(0, 0)): θ = 0
// is used; at r = 0 every θ is the same point, at r = 1 (N = -L) the map's rim at θ = 0 is taken.
HDS_FN vec2 hdsLitSpherePolar(vec3 nl) {
  float xy2 = nl.x * nl.x + nl.y * nl.y;
  if (!(xy2 > HDS_POLE_LENGTH2)) {
    return vec2(nl.z >= 0.0f ? 0.0f : 1.0f, 0.0f);
  }
  return vec2(atan(sqrt(xy2), nl.z) / HDS_PI, atan(nl.y, nl.x));
}

// (u, v) = (r cos θ, r sin θ) in [-1, 1]².
HDS_FN vec2 hdsPolarToUv(float r, float theta) {
  return vec2(r * cos(theta), r * sin(theta));
}

// Texture coordinates of the map: st = (u, v) / 2 + 1/2 (t up, as primvars:st).
HDS_FN vec2 hdsLitSphereUvToSt(vec2 uv) {
  return uv * 0.5f + vec2(0.5f);
}

// r' of Eq. 6.9 for the offset h (clamped to [-1, 1]): h = 1 gives r' = 0 (brightest), h = -1
// gives r' = 1 (darkest), h = 0 keeps r.
HDS_FN float hdsOffsetRadius(float r, float h) {
  float hc = clamp(h, -1.0f, 1.0f);
  if (hc <= 0.0f) {
    return hdsHermite(hc, -1.0f, 0.0f) * (r - 1.0f) + 1.0f;
  }
  return (1.0f - hdsHermite(hc, 0.0f, 1.0f)) * r;
}

// hdsPolarToUv(hdsOffsetRadius(r, h), θ) for (r, θ) = hdsLitSpherePolar(nl), with (cos θ, sin θ)
// taken as (N_lx, N_ly) / ||(N_lx, N_ly)|| instead of through atan2, cos and sin; the same
// pole convention (θ = 0).
HDS_FN vec2 hdsLitSphereOffsetUv(vec3 nl, float h) {
  float xy2 = nl.x * nl.x + nl.y * nl.y;
  if (!(xy2 > HDS_POLE_LENGTH2)) {
    return vec2(hdsOffsetRadius(nl.z >= 0.0f ? 0.0f : 1.0f, h), 0.0f);
  }
  float xy = sqrt(xy2);
  return hdsOffsetRadius(atan(xy, nl.z) / HDS_PI, h) * vec2(nl.x, nl.y) / xy;
}

// Rim lighting h_r (Eq. 6.10) with μ = strength and η = size (radians). As printed, Eq. 6.10
// measures |arccos(N·V)| from the view direction, which peaks facing the viewer; a rim glows at
// the silhouette, so the angle is measured from the silhouette instead, ψ = π/2 - arccos(N·V):
// h_r = μ C(ψ, η, 0) is μ at the silhouette, fading to 0 at η above it. η <= 0 gives no rim;
// η = π leaves μ / 2 facing the viewer.
HDS_FN float hdsRimOffset(vec3 N, vec3 V, float strength, float size) {
  if (!(size > 0.0f)) {
    return 0.0f;
  }
  float psi = 0.5f * HDS_PI - safeAcos(dot(N, V));
  return strength * hdsHermite(psi, min(size, HDS_PI), 0.0f);
}

// Shading-stroke offset h_s from a gray stroke texture: 0.5 is no offset, 1 is +strength, 0 is
// -strength.
HDS_FN float hdsStrokeOffset(float gray, float strength) {
  return strength * (2.0f * gray - 1.0f);
}

struct LitSphereParams {
  int specularModel;        // HDS_SPECULAR_*
  int orientation;          // HDS_ORIENT_*
  float lightViewRoll;      // radians about L of the `light` orientation's view (hdsRollFrame)
  vec2 highlightTranslate;  // (α, β) of Eq. 6.6
  float highlightRotate;    // φ of Eq. 6.7, radians
  vec2 highlightScale;      // (γ, δ) of Eq. 6.8
  float rimStrength;        // μ
  float rimSize;            // η, radians
  float strokeStrength;
  float edgeWidth;          // β^w (scalar for the lit sphere)
  float edgeHeight;         // β^h
};

// The offset h of a pixel: rim + strokes + the mesh's diffuse offset + the edge offset.
HDS_FN float hdsLitSphereOffset(LitSphereParams p, vec3 N, vec3 V, float strokeGray, float diffuseOffset,
                         float E) {
  return hdsRimOffset(N, V, p.rimStrength, p.rimSize) +
         hdsStrokeOffset(strokeGray, p.strokeStrength) + diffuseOffset +
         hdsEdgeOffset(E, p.edgeWidth, p.edgeHeight);
}

// t of Eq. 6.4: 2(π - arccos(L·V)) / π clamped to [0, 1]; 1 while the light is in front
// (L·V >= 0), 0 when light and view are opposite.
HDS_FN float hdsHalfVectorBlend(vec3 L, vec3 V) {
  return clamp(2.0f * (HDS_PI - safeAcos(dot(L, V))) / HDS_PI, 0.0f, 1.0f);
}

// H' = R_t(H, L, t) (Eq. 6.4): t = 1 keeps the Blinn half vector H, t = 0 gives L, so the
// highlight follows the diffuse behavior as the light moves behind the object.
HDS_FN vec3 hdsModifiedHalfVector(vec3 L, vec3 V) {
  return hdsSlerp(L, hdsHalfVector(L, V), hdsHalfVectorBlend(L, V));
}

// A(u, v) = A_d(A_r(A_t(u, v))) (Eq. 6.5 - 6.8). A zero scale (|γ| or |δ| below 1e-6) would
// divide by zero: the highlight vanishes instead (the caller gets a point far outside the map).
HDS_FN vec2 hdsHighlightTransform(vec2 uv, vec2 translate, float rotate, vec2 scale) {
  vec2 t = uv - translate;                       // Eq. 6.6
  float c = cos(-rotate);
  float s = sin(-rotate);
  vec2 r = vec2(t.x * c - t.y * s, t.x * s + t.y * c);  // Eq. 6.7: (u, v) times the matrix
  if (abs(scale.x) < 1.0e-6f || abs(scale.y) < 1.0e-6f) {
    return vec2(1.0e6f, 1.0e6f);
  }
  return vec2(r.x / scale.x, r.y / scale.y);     // Eq. 6.8
}

struct LitSphereCoords {
  vec2 diffuseSt;
  vec2 specularSt;
  float specularVisible;  // 0: no specular here (model none, zero scale, outside the disk)
};

// Map coordinates of one light's layer. N, V unit, V toward the eye; L unit toward the light;
// (Vx, Vy, Vz) the camera's right, up and backward axes; T, B the surface tangent and bitangent
// (dPdu, dPdv; only the tangent orientation reads them); h the offset of hdsLitSphereOffset.
HDS_FN LitSphereCoords hdsLitSphereCoords(LitSphereParams p, vec3 N, vec3 V, vec3 L, vec3 Vx, vec3 Vy,
                                   vec3 Vz, vec3 T, vec3 B, float h) {
  LitSphereCoords c;
  c.specularVisible = 0.0f;
  if (p.orientation == HDS_ORIENT_VIEW) {
    vec2 uv = vec2(dot(N, Vx), dot(N, Vy));  // Eq. 6.1
    float r = length(uv);
    vec2 dir = safeNormalize2(uv, vec2(1.0f, 0.0f));
    vec2 shifted = dir * min(hdsOffsetRadius(r, h), 1.0f);
    c.diffuseSt = hdsLitSphereUvToSt(shifted);
    c.specularSt = c.diffuseSt;
    c.specularVisible = p.specularModel == HDS_SPECULAR_NONE ? 0.0f : 1.0f;
    return c;
  }
  LightSpaceFrame diffuseFrame = hdsOrientedFrame(p.orientation, L, Vx, Vy, Vz, T, B, p.lightViewRoll);
  c.diffuseSt = hdsLitSphereUvToSt(hdsLitSphereOffsetUv(hdsToLightSpace(N, diffuseFrame), h));
  c.specularSt = vec2(0.5f);
  if (p.specularModel == HDS_SPECULAR_NONE) {
    return c;
  }
  vec3 specularNl;
  if (p.specularModel == HDS_SPECULAR_PHONG) {
    // The reflected view V' = 2(V·N)N - V in place of N in Eq. 6.2.
    specularNl = hdsToLightSpace(reflect(-V, N), diffuseFrame);
  } else {
    // Blinn: the modified half vector H' (Eq. 6.4) in place of L in Eq. 6.2.
    LightSpaceFrame halfFrame =
        hdsOrientedFrame(p.orientation, hdsModifiedHalfVector(L, V), Vx, Vy, Vz, T, B,
                         p.lightViewRoll);
    specularNl = hdsToLightSpace(N, halfFrame);
  }
  vec2 uv = hdsHighlightTransform(hdsLitSphereOffsetUv(specularNl, h), p.highlightTranslate,
                                  p.highlightRotate, p.highlightScale);
  c.specularVisible = dot(uv, uv) <= 1.0f ? 1.0f : 0.0f;
  c.specularSt = c.specularVisible > 0.0f ? hdsLitSphereUvToSt(uv) : vec2(0.5f);
  return c;
}

// The light's radiance at the point, spot cone included (layers and weights use it).
HDS_FN vec3 hdsLitSphereRadiance(ShadingLight light, vec3 L) {
  return light.radiance * hdsConeWeight(light, L);
}

// One light's layer: the specular sample (associated alpha, as OpenImageIO reads it) over the
// diffuse sample, times the light's radiance.
HDS_FN vec3 hdsLitSphereLayer(vec4 diffuseSample, vec4 specularSample, float specularVisible,
                       vec3 radiance) {
  float a = clamp(specularSample.w * specularVisible, 0.0f, 1.0f);
  vec3 spec = vec3(specularSample.x, specularSample.y, specularSample.z) * specularVisible;
  vec3 diffuse = vec3(diffuseSample.x, diffuseSample.y, diffuseSample.z);
  return (spec + diffuse * (1.0f - a)) * radiance;
}

// A light's weight in the blend of layers: its brightness term mapped to [0, 1],
// (N·L + 1) / 2, times its luminance, so a light facing the point and a brighter light count more.
HDS_FN float hdsLitSphereLightWeight(vec3 N, vec3 L, vec3 radiance) {
  return 0.5f * (clamp(dot(N, L), -1.0f, 1.0f) + 1.0f) * max(hdsLuminance(radiance), 0.0f);
}

// Weighted blend of the lights' layers; one light returns its layer unchanged.
struct LayerBlend {
  vec3 first;
  vec3 weightedSum;
  float weightSum;
  vec3 plainSum;
  int count;
};

HDS_FN LayerBlend hdsLayerBlendBegin() {
  LayerBlend b;
  b.first = vec3(0.0f);
  b.weightedSum = vec3(0.0f);
  b.weightSum = 0.0f;
  b.plainSum = vec3(0.0f);
  b.count = 0;
  return b;
}

HDS_FN LayerBlend hdsLayerBlendAdd(LayerBlend b, vec3 layer, float weight) {
  if (b.count == 0) {
    b.first = layer;
  }
  b.weightedSum += layer * max(weight, 0.0f);
  b.weightSum += max(weight, 0.0f);
  b.plainSum += layer;
  b.count += 1;
  return b;
}

// Every weight 0 (all lights black or exactly behind): the plain average.
HDS_FN vec3 hdsLayerBlendResolve(LayerBlend b) {
  if (b.count == 1) {
    return b.first;
  }
  if (b.weightSum > 0.0f) {
    return b.weightedSum / b.weightSum;
  }
  return b.count > 0 ? b.plainSum / float(b.count) : vec3(0.0f);
}

// Where a pixel lit by no light samples the diffuse map: the rim (r = 1, θ = 0), the darkest tone.
HDS_FN vec2 hdsLitSphereUnlitSt() {
  return hdsLitSphereUvToSt(vec2(1.0f, 0.0f));
}

#endif  // HDS_LITSPHERE_GLSL
