#include "delegate/mesh_draw_data.h"

namespace hds {

int AttributeWidth(DrawAttribute a) {
  switch (a) {
    case DrawAttribute::Position:
    case DrawAttribute::Normal:
    case DrawAttribute::DisplayColor:
      return 3;
    case DrawAttribute::St:
    case DrawAttribute::DetailSt:
      return 2;
    case DrawAttribute::DiffuseOffset:
    case DrawAttribute::SpecularOffset:
    case DrawAttribute::DisplayOpacity:
      return 1;
    case DrawAttribute::Count:
      break;
  }
  return 0;
}

const char* AttributeName(DrawAttribute a) {
  switch (a) {
    case DrawAttribute::Position:
      return "points";
    case DrawAttribute::Normal:
      return "normals";
    case DrawAttribute::St:
      return "st";
    case DrawAttribute::DiffuseOffset:
      return "stylized:diffuseOffset";
    case DrawAttribute::SpecularOffset:
      return "stylized:specularOffset";
    case DrawAttribute::DisplayColor:
      return "displayColor";
    case DrawAttribute::DisplayOpacity:
      return "displayOpacity";
    case DrawAttribute::DetailSt:
      return "";  // named by the material: MeshPrim::SetDetailPrimvar
    case DrawAttribute::Count:
      break;
  }
  return "";
}

}  // namespace hds
