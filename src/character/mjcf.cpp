#include "character/mjcf.h"

#include <cstdio>
#include <sstream>
#include <stdexcept>
#include <vector>

namespace kw {
namespace {

const char* integrator_name(MjIntegrator i) {
  switch (i) {
    case MjIntegrator::kEuler:
      return "Euler";
    case MjIntegrator::kRk4:
      return "RK4";
    case MjIntegrator::kImplicit:
      return "implicit";
  }
  return "Euler";
}

const char* solver_name(MjSolver s) {
  switch (s) {
    case MjSolver::kPgs:
      return "PGS";
    case MjSolver::kCg:
      return "CG";
    case MjSolver::kNewton:
      return "Newton";
  }
  return "Newton";
}

const char* cone_name(MjCone c) {
  return c == MjCone::kElliptic ? "elliptic" : "pyramidal";
}

// the skeleton is built in code, but a broken one must not reach MuJoCo as a silently wrong model
void validate(const Skeleton& sk) {
  if (sk.size() == 0) throw std::invalid_argument("make_mjcf: empty skeleton");
  for (int b = 0; b < sk.size(); ++b) {
    const Body& body = sk[b];
    const std::string what = "make_mjcf: body '" + body.name + "' ";
    if (body.name.empty())
      throw std::invalid_argument("make_mjcf: body " + std::to_string(b) + " has no name");
    if (sk.find(body.name) != b) throw std::invalid_argument(what + "is not unique");
    if ((b == 0) != (body.parent < 0)) throw std::invalid_argument(what + "must be the only root");
    if (body.parent >= b) throw std::invalid_argument(what + "comes before its parent");
    if ((body.joint == JointType::kFree) != (b == 0))
      throw std::invalid_argument(what + "needs a free joint if and only if it is the root");
    if (!(body.mass > 0.0)) throw std::invalid_argument(what + "has no mass");
    if (body.joint == JointType::kHinge &&
        (body.hinge_axis.norm() == 0.0 || !(body.range_min < body.range_max)))
      throw std::invalid_argument(what + "has a bad hinge axis or range");
  }
}

// <geom .../> of one body: its centre is the body's CM and its mass the body's
std::string geom_xml(const Body& body, const MjcfOptions& o) {
  const Geom& g = body.geom;
  std::string s = "<geom name=\"" + mjcf_geom_name(body) + "\"";
  switch (g.shape) {
    case Shape::kCapsule:
      s += " type=\"capsule\" fromto=\"" + mjcf_vec(g.from) + " " + mjcf_vec(g.to) + "\" size=\"" +
           mjcf_number(g.radius) + "\"";
      break;
    case Shape::kBox:
      s += " type=\"box\" pos=\"" + mjcf_vec(g.from) + "\" size=\"" + mjcf_vec(g.half_size) + "\"";
      break;
    case Shape::kSphere:
      s += " type=\"sphere\" pos=\"" + mjcf_vec(g.from) + "\" size=\"" + mjcf_number(g.radius) +
           "\"";
      break;
  }
  s += " mass=\"" + mjcf_number(body.mass) + "\" contype=\"" + std::to_string(o.character_contype) +
       "\" conaffinity=\"" + std::to_string(o.character_conaffinity) + "\"/>";
  return s;
}

std::string joint_xml(const Body& body, const MjcfOptions& o) {
  const std::string name = "name=\"" + mjcf_joint_name(body) + "\"";
  // internal joints get the same armature and damping on every DoF
  const std::string passive = " armature=\"" + mjcf_number(o.joint_armature) + "\" damping=\"" +
                              mjcf_number(o.joint_damping) + "\"";
  switch (body.joint) {
    case JointType::kFree:
      return "<freejoint " + name + "/>";
    case JointType::kBall:
      return "<joint " + name + " type=\"ball\" pos=\"0 0 0\"" + passive + "/>";
    case JointType::kHinge:
      return "<joint " + name + " type=\"hinge\" pos=\"0 0 0\" axis=\"" +
             mjcf_vec(body.hinge_axis.normalized()) + "\" limited=\"true\" range=\"" +
             mjcf_number(body.range_min) + " " + mjcf_number(body.range_max) + "\"" + passive +
             "/>";
  }
  return "";
}

// depth-first, so each body's children are nested inside it
void body_xml(const Skeleton& sk, const std::vector<std::vector<int>>& children, int b,
              const MjcfOptions& o, int depth, std::ostringstream& out) {
  const std::string pad(2 * depth, ' ');
  const Body& body = sk[b];
  out << pad << "<body name=\"" << body.name << "\" pos=\"" << mjcf_vec(body.offset) << "\">\n";
  out << pad << "  " << joint_xml(body, o) << "\n";
  out << pad << "  " << geom_xml(body, o) << "\n";
  for (const auto& [name, xml] : o.body_attachments_xml)
    if (name == body.name) out << xml << "\n";
  for (int c : children[b]) body_xml(sk, children, c, o, depth + 1, out);
  out << pad << "</body>\n";
}

}  // namespace

// 17 significant digits round-trip every double; + 0.0 turns -0 into 0
std::string mjcf_number(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", x + 0.0);
  return buf;
}

std::string mjcf_vec(const Vec3& v) {
  return mjcf_number(v.x()) + " " + mjcf_number(v.y()) + " " + mjcf_number(v.z());
}

std::string mjcf_joint_name(const Body& body) {
  return body.name + "_joint";
}
std::string mjcf_geom_name(const Body& body) {
  return body.name + "_geom";
}

std::string make_mjcf(const Skeleton& sk, const MjcfOptions& o) {
  validate(sk);
  for (const auto& attachment : o.body_attachments_xml)
    if (sk.find(attachment.first) < 0)
      throw std::invalid_argument("make_mjcf: attachment to unknown body '" + attachment.first +
                                  "'");
  std::vector<std::vector<int>> children(sk.size());
  for (int b = 1; b < sk.size(); ++b) children[sk[b].parent].push_back(b);

  std::ostringstream out;
  out << "<mujoco model=\"" << o.model_name << "\">\n";
  // angles in radians as everywhere in the code; inertias come from the geoms, whose masses are
  // the skeleton's
  out << "  <compiler angle=\"radian\" inertiafromgeom=\"true\"/>\n";
  out << "  <option timestep=\"" << mjcf_number(o.timestep) << "\" gravity=\""
      << mjcf_vec(o.gravity) << "\" integrator=\"" << integrator_name(o.integrator)
      << "\" solver=\"" << solver_name(o.solver) << "\" cone=\"" << cone_name(o.cone)
      << "\" iterations=\"" << o.solver_iterations << "\" tolerance=\""
      << mjcf_number(o.solver_tolerance) << "\"/>\n";
  out << "  <size nconmax=\"" << o.max_contacts << "\" njmax=\"" << o.max_constraint_rows
      << "\"/>\n";
  // contact parameters for every geom, the floor's and extra bodies' included
  out << "  <default>\n"
      << "    <geom condim=\"" << o.condim << "\" friction=\"" << mjcf_number(o.friction) << " "
      << mjcf_number(o.torsional_friction()) << " " << mjcf_number(o.rolling_friction)
      << "\" solref=\"" << mjcf_number(o.solref_timeconst) << " " << mjcf_number(o.solref_dampratio)
      << "\"/>\n"
      << "  </default>\n";
  const bool checker = o.include_floor && o.floor_checker;
  if (checker || o.plain_sky) out << "  <asset>\n";
  // MuJoCo's builtin checker has 2 x 2 squares, and on a plane texuniform repeats it every
  // 2 / texrepeat m (measured), so a square's edge is 1 / texrepeat
  if (checker)
    out << "    <texture name=\"floor_checker\" type=\"2d\" builtin=\"checker\" width=\"256\" "
           "height=\"256\" rgb1=\"0.82 0.84 0.87\" rgb2=\"0.68 0.71 0.75\"/>\n"
        << "    <material name=\"floor_material\" texture=\"floor_checker\" texuniform=\"true\" "
           "texrepeat=\""
        << mjcf_number(1.0 / o.floor_checker_size) << " " << mjcf_number(1.0 / o.floor_checker_size)
        << "\"/>\n";
  // "flat" fills the skybox with rgb1 and its bottom face with rgb2
  if (o.plain_sky)
    out << "    <texture name=\"sky\" type=\"skybox\" builtin=\"flat\" width=\"16\" height=\"16\" "
           "rgb1=\""
        << mjcf_vec(o.sky_rgb) << "\" rgb2=\"" << mjcf_vec(o.sky_rgb) << "\"/>\n";
  if (checker || o.plain_sky) out << "  </asset>\n";
  out << "  <worldbody>\n";
  if (o.include_floor)
    out << "    <geom name=\"" << kFloorGeomName << "\" type=\"plane\" size=\""
        << mjcf_number(o.floor_half_size) << " " << mjcf_number(o.floor_half_size)
        << " 1\" contype=\"" << o.floor_contype << "\" conaffinity=\"" << o.floor_conaffinity
        << "\"" << (checker ? " material=\"floor_material\"" : "") << "/>\n";
  body_xml(sk, children, 0, o, 2, out);
  if (!o.extra_bodies_xml.empty()) out << o.extra_bodies_xml << "\n";
  out << "  </worldbody>\n";
  out << "</mujoco>\n";
  return out.str();
}

}  // namespace kw
