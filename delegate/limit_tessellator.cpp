#include "delegate/limit_tessellator.h"

#include <opensubdiv/far/patchTableFactory.h>
#include <opensubdiv/far/primvarRefiner.h>
#include <opensubdiv/far/ptexIndices.h>

#include <cmath>
#include <cstring>

#include "delegate/primvar_rows.h"

namespace hds {

namespace Far = OpenSubdiv::Far;
namespace Sdc = OpenSubdiv::Sdc;

namespace {

// Adaptive isolation around extraordinary vertices and creases: the Gregory end caps cover
// 1/64 of a face's side next to each extraordinary vertex.
constexpr int kIsolationLevel = 6;
constexpr int kMaxPatchPoints = 64;  // more than any patch type's control points (20)

bool Fail(std::string* error, const std::string& message) {
  if (error) *error = message;
  return false;
}

}  // namespace

bool LimitTessellator::Build(Far::TopologyRefiner& refiner, int rate, bool leftHanded,
                             std::string* error) {
  const Sdc::SchemeType scheme = refiner.GetSchemeType();
  if (scheme != Sdc::SCHEME_CATMARK && scheme != Sdc::SCHEME_LOOP)
    return Fail(error, "limit evaluation needs the catmullClark or loop scheme");
  if (rate < 1 || rate > 64)
    return Fail(error, "limit tessellation rate " + std::to_string(rate) + " is outside 1..64");
  refiner_ = &refiner;
  leftHanded_ = leftHanded;
  const int channels = refiner.GetNumFVarChannels();
  Far::PatchTableFactory::Options options(kIsolationLevel);
  options.SetEndCapType(Far::PatchTableFactory::Options::ENDCAP_GREGORY_BASIS);
  options.generateFVarTables = channels > 0;
  options.generateFVarLegacyLinearPatches = false;  // smooth face-varying patches, as refined
  options.useInfSharpPatch = true;
  refiner.RefineAdaptive(options.GetRefineAdaptiveOptions());
  patches_.reset(Far::PatchTableFactory::Create(refiner, options));
  if (!patches_) return Fail(error, "OpenSubdiv could not build the patch table");

  const Far::PatchMap map(*patches_);
  const Far::PtexIndices ptex(refiner);
  const Far::TopologyLevel& base = refiner.GetLevel(0);
  const bool quads = scheme == Sdc::SCHEME_CATMARK;
  faceVarying_.assign(size_t(channels), Weights{});
  double wp[kMaxPatchPoints], wdu[kMaxPatchPoints], wdv[kMaxPatchPoints];
  auto record = [&](Weights& w, Far::ConstIndexArray points, bool derivatives) {
    for (int i = 0; i < points.size(); ++i) {
      w.points.push_back(points[i]);
      w.p.push_back(float(wp[i]));
      if (derivatives) {
        w.du.push_back(float(wdu[i]));
        w.dv.push_back(float(wdv[i]));
      }
    }
    w.offsets.push_back(int(w.points.size()));
  };
  auto sample = [&](int face, double u, double v) {
    const Far::PatchTable::PatchHandle* h = map.FindPatch(face, u, v);
    if (!h) return false;
    patches_->EvaluateBasis(*h, u, v, wp, wdu, wdv);
    record(vertex_, patches_->GetPatchVertices(*h), true);
    patches_->EvaluateBasisVarying(*h, u, v, wp);
    record(varying_, patches_->GetPatchVaryingVertices(*h), false);
    for (int c = 0; c < channels; ++c) {
      patches_->EvaluateBasisFaceVarying(*h, u, v, wp, nullptr, nullptr, nullptr, nullptr, nullptr,
                                         c);
      record(faceVarying_[size_t(c)], patches_->GetPatchFVarValues(*h, c), false);
    }
    return true;
  };
  auto triangle = [&](uint32_t a, uint32_t b, uint32_t c, int coarseFace) {
    if (leftHanded) std::swap(b, c);
    triangles_.insert(triangles_.end(), {a, b, c});
    triangleCoarseFace_.push_back(coarseFace);
  };

  const int n = rate;
  for (int f = 0; f < base.GetNumFaces(); ++f) {
    if (base.IsFaceHole(f)) continue;
    // Catmull-Clark n-gons are n quad ptex faces, one per corner.
    const int corners = base.GetFaceVertices(f).size();
    const int subFaces = quads && corners != 4 ? corners : 1;
    for (int k = 0; k < subFaces; ++k) {
      const int face = ptex.GetFaceId(f) + k;
      const uint32_t first = uint32_t(SampleCount());
      if (quads) {
        // (u, v) grid, u fastest; triangles counter-clockwise in (u, v) like the face.
        for (int j = 0; j <= n; ++j)
          for (int i = 0; i <= n; ++i)
            if (!sample(face, double(i) / n, double(j) / n))
              return Fail(error, "no patch at face " + std::to_string(f));
        auto at = [&](int i, int j) { return first + uint32_t(j * (n + 1) + i); };
        for (int j = 0; j < n; ++j)
          for (int i = 0; i < n; ++i) {
            triangle(at(i, j), at(i + 1, j), at(i + 1, j + 1), f);
            triangle(at(i, j), at(i + 1, j + 1), at(i, j + 1), f);
          }
      } else {
        // Triangle domain u + v <= 1: row j holds n + 1 - j samples.
        std::vector<uint32_t> rowStart(size_t(n) + 2, first);
        for (int j = 0; j <= n; ++j) {
          for (int i = 0; i + j <= n; ++i)
            if (!sample(face, double(i) / n, double(j) / n))
              return Fail(error, "no patch at face " + std::to_string(f));
          rowStart[size_t(j) + 1] = uint32_t(SampleCount());
        }
        auto at = [&](int i, int j) { return rowStart[size_t(j)] + uint32_t(i); };
        for (int j = 0; j < n; ++j)
          for (int i = 0; i + j < n; ++i) {
            triangle(at(i, j), at(i + 1, j), at(i, j + 1), f);
            if (i + j + 1 < n) triangle(at(i + 1, j), at(i + 1, j + 1), at(i, j + 1), f);
          }
      }
    }
  }
  return true;
}

void LimitTessellator::ControlPoints(int kind, int channel, const float* coarse, int width,
                                     std::vector<float>* points) const {
  auto count = [&](int l) {
    const Far::TopologyLevel& level = refiner_->GetLevel(l);
    return size_t(kind == 2 ? level.GetNumFVarValues(channel) : level.GetNumVertices());
  };
  size_t refined = 0;
  for (int l = 0; l < refiner_->GetNumLevels(); ++l) refined += count(l);
  const size_t local = size_t(kind == 0   ? patches_->GetNumLocalPoints()
                              : kind == 1 ? patches_->GetNumLocalPointsVarying()
                                          : patches_->GetNumLocalPointsFaceVarying(channel));
  points->assign((refined + local) * size_t(width), 0.0f);
  std::memcpy(points->data(), coarse, count(0) * size_t(width) * sizeof(float));
  // Level by level, each level's vertices after the previous one's, as the patches index them.
  const Far::PrimvarRefiner primvarRefiner(*refiner_);
  float* src = points->data();
  for (int l = 1; l < refiner_->GetNumLevels(); ++l) {
    float* dst = src + count(l - 1) * size_t(width);
    rows::InterpolateLevel(primvarRefiner, kind, channel, l, src, dst, width);
    src = dst;
  }
  const Far::StencilTableReal<float>* table =
      kind == 0   ? patches_->GetLocalPointStencilTable<float>()
      : kind == 1 ? patches_->GetLocalPointVaryingStencilTable<float>()
                  : patches_->GetLocalPointFaceVaryingStencilTable<float>(channel);
  if (table && local > 0)
    rows::WithRows(points->data(), points->data() + refined * size_t(width), width,
                   [&](auto s, auto d) { table->UpdateValues(s, d); });
}

void LimitTessellator::Evaluate(int kind, int channel, const float* coarse, int width,
                                std::vector<float>* out, std::vector<float>* du,
                                std::vector<float>* dv) const {
  if (!patches_ || (kind == 2 && (channel < 0 || channel >= int(faceVarying_.size()))))
    return out->clear();
  std::vector<float> cp;
  ControlPoints(kind, channel, coarse, width, &cp);
  const Weights& w = kind == 0 ? vertex_ : kind == 1 ? varying_ : faceVarying_[size_t(channel)];
  const bool derivatives = kind == 0 && (du || dv);
  const size_t n = size_t(SampleCount()), wd = size_t(width);
  out->resize(n * wd);
  if (derivatives) {
    if (du) du->resize(n * wd);
    if (dv) dv->resize(n * wd);
  }
  std::vector<double> acc(3 * wd);
  for (size_t s = 0; s < n; ++s) {
    std::fill(acc.begin(), acc.end(), 0.0);
    for (int k = w.offsets[s]; k < w.offsets[s + 1]; ++k) {
      const float* q = cp.data() + size_t(w.points[size_t(k)]) * wd;
      for (size_t c = 0; c < wd; ++c) acc[c] += double(w.p[size_t(k)]) * q[c];
      if (derivatives)
        for (size_t c = 0; c < wd; ++c) {
          acc[wd + c] += double(w.du[size_t(k)]) * q[c];
          acc[2 * wd + c] += double(w.dv[size_t(k)]) * q[c];
        }
    }
    for (size_t c = 0; c < wd; ++c) (*out)[s * wd + c] = float(acc[c]);
    if (derivatives)
      for (size_t c = 0; c < wd; ++c) {
        if (du) (*du)[s * wd + c] = float(acc[wd + c]);
        if (dv) (*dv)[s * wd + c] = float(acc[2 * wd + c]);
      }
  }
}

void LimitTessellator::Normals(const float* coarsePoints, std::vector<float>* normals) const {
  std::vector<float> p, du, dv;
  Evaluate(0, 0, coarsePoints, 3, &p, &du, &dv);
  const size_t n = size_t(SampleCount());
  normals->assign(n * 3, 0.0f);
  const double sign = leftHanded_ ? -1.0 : 1.0;
  std::vector<size_t> degenerate;
  for (size_t s = 0; s < n; ++s) {
    const double ax = du[3 * s], ay = du[3 * s + 1], az = du[3 * s + 2];
    const double bx = dv[3 * s], by = dv[3 * s + 1], bz = dv[3 * s + 2];
    const double cx = ay * bz - az * by, cy = az * bx - ax * bz, cz = ax * by - ay * bx;
    const double len = std::sqrt(cx * cx + cy * cy + cz * cz);
    if (len > 1e-30 && std::isfinite(len)) {
      (*normals)[3 * s] = float(sign * cx / len);
      (*normals)[3 * s + 1] = float(sign * cy / len);
      (*normals)[3 * s + 2] = float(sign * cz / len);
    } else {
      degenerate.push_back(s);
    }
  }
  if (degenerate.empty()) return;
  // Collapsed tangents (degenerate cages): the area-weighted normal of the sample triangles.
  std::vector<double> area(n * 3, 0.0);
  for (size_t t = 0; t + 2 < triangles_.size(); t += 3) {
    const float* a = &p[3 * size_t(triangles_[t])];
    const float* b = &p[3 * size_t(triangles_[t + 1])];
    const float* c = &p[3 * size_t(triangles_[t + 2])];
    const double e1[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]};
    const double e2[3] = {c[0] - a[0], c[1] - a[1], c[2] - a[2]};
    const double x = e1[1] * e2[2] - e1[2] * e2[1], y = e1[2] * e2[0] - e1[0] * e2[2],
                 z = e1[0] * e2[1] - e1[1] * e2[0];
    for (int k = 0; k < 3; ++k) {
      double* o = &area[3 * size_t(triangles_[t + k])];
      o[0] += x, o[1] += y, o[2] += z;
    }
  }
  for (size_t s : degenerate) {
    const double* o = &area[3 * s];
    const double len = std::sqrt(o[0] * o[0] + o[1] * o[1] + o[2] * o[2]);
    float* out = &(*normals)[3 * s];
    if (len > 1e-30 && std::isfinite(len))
      out[0] = float(o[0] / len), out[1] = float(o[1] / len), out[2] = float(o[2] / len);
    else
      out[2] = 1.0f;
  }
}

}  // namespace hds
