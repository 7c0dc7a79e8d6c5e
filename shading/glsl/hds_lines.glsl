// Ink lines from the g-buffer (docs/lines.md): which discontinuity lies between two neighbouring
// pixels, who owns it, how wide it is drawn and how much of a pixel it covers. A line is centred
// on the pixel edge between the two samples; its coverage falls off with the pixel's distance to
// that edge, so it is anti-aliased at one sample per pixel.
#ifndef HDS_LINES_GLSL
#define HDS_LINES_GLSL

#include "hds_edge.glsl"
#include "hds_math.glsl"

// Line types: the lines AOV's type channel, and bit (1 << type) of LineStyle::types.
const int HDS_LINE_NONE = 0;
const int HDS_LINE_OUTLINE = 1;       // depth discontinuity, or a surface against the background
const int HDS_LINE_CREASE = 2;        // one surface bending by more than the crease angle
const int HDS_LINE_MATERIAL = 3;      // one prim, the material changes, depth continuous
const int HDS_LINE_OBJECT = 4;        // two prims touching, depth continuous
const int HDS_LINE_INTERSECTION = 5;  // two prims crossing

// Neighbouring surfaces are apart (an outline) when neither continues to the other's depth
// within this fraction of the depth.
const float HDS_LINE_DEPTH_GAP = 0.02f;
// Two touching prims cross (an intersection) when each goes on behind the other by more than
// this fraction of the depth; coplanar touching prims do not.
const float HDS_LINE_CROSSING = 1.0e-5f;

// One g-buffer sample: view depth (0 = background), view-space normal, material and prim ids.
struct LineSample {
  float depth;
  vec3 normal;
  float material;
  float prim;
};

// What lies between two neighbouring samples a and b: the line type (HDS_LINE_CREASE for any
// pair on one surface; the owner's crease angle decides), whether b is the nearer sample (it
// owns outlines and creases), and the cosine of the normals' angle.
struct LineRelation {
  int type;
  bool nearB;
  float normalCos;
};

HDS_FN bool hdsIsBackground(LineSample s) {
  return !(s.depth > 0.0f);
}

HDS_FN bool hdsSameSurface(LineSample a, LineSample b) {
  return a.prim == b.prim && a.material == b.material;
}

// The depth the surface seen at `at` has one pixel further on, away from `behind` (the pixel on
// at's other side): 1 / depth is linear across the screen on a plane in perspective, depth
// itself in an orthographic view. With `behind` on another surface there is no slope to follow.
HDS_FN float hdsContinuedDepth(LineSample at, LineSample behind, bool orthographic) {
  if (hdsIsBackground(behind) || !hdsSameSurface(at, behind)) {
    return at.depth;
  }
  if (orthographic) {
    return 2.0f * at.depth - behind.depth;
  }
  float inverse = 2.0f / at.depth - 1.0f / behind.depth;
  return inverse > 0.0f ? 1.0f / inverse : 1.0e30f;  // the plane passes the horizon
}

// The relation between neighbours a and b; aBehind lies before a and bBeyond after b on the
// same row or column (they give each surface's slope).
HDS_FN LineRelation hdsLineRelation(LineSample aBehind, LineSample a, LineSample b,
                                    LineSample bBeyond, bool orthographic) {
  LineRelation r;
  r.type = HDS_LINE_NONE;
  r.normalCos = dot(a.normal, b.normal);
  bool aBackground = hdsIsBackground(a);
  bool bBackground = hdsIsBackground(b);
  r.nearB = aBackground || (!bBackground && b.depth < a.depth);
  if (aBackground && bBackground) {
    return r;
  }
  if (aBackground || bBackground) {
    r.type = HDS_LINE_OUTLINE;
    return r;
  }
  float aAtB = hdsContinuedDepth(a, aBehind, orthographic);
  float bAtA = hdsContinuedDepth(b, bBeyond, orthographic);
  float depth = min(a.depth, b.depth);
  float gap = HDS_LINE_DEPTH_GAP * depth;
  bool touching = abs(a.depth - b.depth) <= gap || abs(aAtB - b.depth) <= gap ||
                  abs(bAtA - a.depth) <= gap;
  if (!touching) {
    r.type = HDS_LINE_OUTLINE;
  } else if (hdsSameSurface(a, b)) {
    r.type = HDS_LINE_CREASE;
  } else if (a.prim == b.prim) {
    r.type = HDS_LINE_MATERIAL;
  } else {
    float crossing = HDS_LINE_CROSSING * depth;
    r.type = (aAtB > b.depth + crossing && bAtA > a.depth + crossing) ? HDS_LINE_INTERSECTION
                                                                      : HDS_LINE_OBJECT;
  }
  return r;
}

// The part of a pixel a line `width` pixels wide covers when the pixel's centre is `distance`
// pixels from the line's centre: the overlap of the pixel's and the line's extents across the
// line. Across a line along the pixel grid the coverages sum to its width.
HDS_FN float hdsLineCoverage(float distance, float width) {
  float halfWidth = 0.5f * max(width, 0.0f);
  return clamp(min(distance + 0.5f, halfWidth) - max(distance - 0.5f, -halfWidth), 0.0f, 1.0f);
}

// A width scale of up to three (x, scale) points sorted by x: linear between them, constant past
// the ends; no points scale by 1.
struct LineCurve {
  vec2 points[3];
  int count;
};

HDS_FN float hdsLineCurve(LineCurve curve, float x) {
  if (curve.count <= 0) {
    return 1.0f;
  }
  if (!(x > curve.points[0].x)) {
    return curve.points[0].y;
  }
  for (int i = 1; i < 3; ++i) {
    if (i >= curve.count) {
      break;
    }
    vec2 a = curve.points[i - 1];
    vec2 b = curve.points[i];
    if (x <= b.x) {
      return b.x > a.x ? mix(a.y, b.y, (x - a.x) / (b.x - a.x)) : b.y;
    }
  }
  return curve.points[min(curve.count, 3) - 1].y;
}

// A material's lines (the inputs:lines:* of docs/stage-vocabulary.md).
struct LineStyle {
  int types;          // bit (1 << type) per drawn line type; 0: no lines
  float width;        // pixels at 1080 image lines
  float opacity;
  float creaseCos;    // cos(inputs:lines:creaseAngle)
  vec3 color;
  bool toneColor;     // color multiplies the shaded colour of the owning surface
  LineCurve depthCurve;  // width scale by view depth
  LineCurve lightCurve;  // width scale by L·N
};

HDS_FN bool hdsDrawsLine(LineStyle style, int type) {
  return ((style.types >> type) & 1) != 0;
}

// The width in pixels of a line owned by a surface at view depth `depth` with `NdotL`, in an image
// `imageHeight` lines high (resolution-independent like the edge field).
HDS_FN float hdsLineWidthPixels(LineStyle style, float depth, float NdotL, float imageHeight) {
  return hdsEdgeWidthPixels(style.width, imageHeight) * max(hdsLineCurve(style.depthCurve, depth), 0.0f) *
         max(hdsLineCurve(style.lightCurve, NdotL), 0.0f);
}

#endif  // HDS_LINES_GLSL
