#include "render/person_colours.h"

#include <algorithm>
#include <string>

namespace kw {

void dress_as_person(mjModel* model, const PersonColours& colours) {
  for (int g = 0; g < model->ngeom; ++g) {
    if (model->geom_bodyid[g] == 0) continue;  // the floor keeps its checker
    const char* body = mj_id2name(model, mjOBJ_BODY, model->geom_bodyid[g]);
    if (!body) continue;
    const std::string name = body;
    const auto has = [&](const char* part) { return name.find(part) != std::string::npos; };
    const std::array<float, 4>& rgba = has("head") || has("forearm") ? colours.skin
                                       : has("chest") || has("abdomen") || has("upper_arm")
                                           ? colours.shirt
                                       : has("foot") ? colours.shoes
                                                     : colours.trousers;
    std::copy(rgba.begin(), rgba.end(), model->geom_rgba + 4 * g);
  }
}

}  // namespace kw
