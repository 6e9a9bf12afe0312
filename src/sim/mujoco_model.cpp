#include "sim/mujoco_model.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <mutex>
#include <stdexcept>
#include <string>

#include "character/mjcf.h"

namespace kw {
namespace {

// MuJoCo keeps the last compiled model in one process-wide slot (for mj_saveLastXML): compile one
// model at a time, so parallel workers loading their own copies never share it
std::mutex load_mutex;

// MuJoCo's own warning handler prints to stdout (among a command's JSON output) and appends to
// MUJOCO_LOG.TXT in whatever folder the program runs in. Warnings go to stderr instead, the same
// kind at most once a second (a blown-up simulation warns at every step; the kind is the text
// before its " Time = "); the counts stay in mjData::warning for whoever checks them.
void warn_on_stderr(const char* message) {
  using Clock = std::chrono::steady_clock;
  static std::mutex mutex;
  static std::string last_kind;
  static Clock::time_point last{};
  static long held_back = 0;
  const std::string text = message;
  const std::string kind = text.substr(0, text.find(" Time = "));
  const std::lock_guard<std::mutex> lock(mutex);
  const Clock::time_point now = Clock::now();
  if (kind == last_kind && now - last < std::chrono::seconds(1)) {
    ++held_back;
    return;
  }
  if (held_back > 0)
    std::fprintf(stderr, "[mujoco] (%ld more of the last warning held back)\n", held_back);
  std::fprintf(stderr, "[mujoco] WARNING: %s\n", message);
  last_kind = kind;
  last = now;
  held_back = 0;
}

// the VFS holds 2000 file name slots (about 2 MB): keep it off the stack, free its files on exit
struct VfsDeleter {
  void operator()(mjVFS* vfs) const {
    mj_deleteVFS(vfs);
    delete vfs;
  }
};

int expected_mj_type(JointType t) {
  switch (t) {
    case JointType::kFree:
      return mjJNT_FREE;
    case JointType::kBall:
      return mjJNT_BALL;
    case JointType::kHinge:
      return mjJNT_HINGE;
  }
  return -1;
}

int id_of(const mjModel* m, int type, const std::string& name, const char* what) {
  const int id = mj_name2id(m, type, name.c_str());
  if (id < 0)
    throw std::invalid_argument("MuJoCo model has no " + std::string(what) + " '" + name + "'");
  return id;
}

// (w, x, y, z) in MuJoCo's order
void write_quat(const Quat& q, double* out) {
  const Quat n = q.normalized();
  out[0] = n.w();
  out[1] = n.x();
  out[2] = n.y();
  out[3] = n.z();
}

Quat read_quat(const double* in) {
  return Quat(in[0], in[1], in[2], in[3]).normalized();
}

}  // namespace

ModelPtr load_model(const std::string& mjcf_xml, std::string* warning) {
  static std::once_flag handler;
  // (a handler the program set itself stays)
  std::call_once(handler, [] {
    if (!mju_user_warning) mju_user_warning = warn_on_stderr;
  });
  const char* kFileName = "kinectwalker.xml";
  std::unique_ptr<mjVFS, VfsDeleter> vfs(new mjVFS);
  mj_defaultVFS(vfs.get());
  // the VFS allocates the file's buffer; one byte more for a terminating zero, so the text ends
  // whether the parser reads by size or as a C string
  const int size = static_cast<int>(mjcf_xml.size()) + 1;
  if (mj_makeEmptyFileVFS(vfs.get(), kFileName, size) != 0)
    throw std::runtime_error("load_model: cannot create the MuJoCo virtual file");
  const int file = mj_findFileVFS(vfs.get(), kFileName);
  std::memcpy(vfs->filedata[file], mjcf_xml.c_str(), size);

  char error[1024] = "";
  mjModel* m = nullptr;
  {
    std::lock_guard<std::mutex> lock(load_mutex);
    m = mj_loadXML(kFileName, vfs.get(), error, sizeof error);
  }
  if (!m) throw std::runtime_error(std::string("MuJoCo could not load the model: ") + error);
  // on success the error buffer holds the compiler's warning, if any
  if (warning) *warning = error;
  return ModelPtr(m);
}

DataPtr make_data(const mjModel* model) {
  mjData* d = mj_makeData(model);
  if (!d) throw std::runtime_error("MuJoCo could not allocate mjData");
  return DataPtr(d);
}

BodyMap make_body_map(const Skeleton& sk, const mjModel* m) {
  BodyMap map;
  const int n = sk.size();
  map.body.resize(n);
  map.joint.resize(n);
  map.qpos_adr.resize(n);
  map.dof_adr.resize(n);
  map.geom.resize(n);
  for (int b = 0; b < n; ++b) {
    const Body& body = sk[b];
    const int id = id_of(m, mjOBJ_BODY, body.name, "body");
    const int jnt = id_of(m, mjOBJ_JOINT, mjcf_joint_name(body), "joint");
    map.body[b] = id;
    map.joint[b] = jnt;
    map.qpos_adr[b] = m->jnt_qposadr[jnt];
    map.dof_adr[b] = m->jnt_dofadr[jnt];
    map.geom[b] = id_of(m, mjOBJ_GEOM, mjcf_geom_name(body), "geom");

    // the model must be the skeleton's: same tree, one joint of the same type on each body
    const std::string what =
        "MuJoCo model does not match the skeleton at body '" + body.name + "': ";
    const int parent = body.parent < 0 ? 0 : map.body[body.parent];  // 0 is the world
    if (m->body_parentid[id] != parent) throw std::invalid_argument(what + "other parent");
    if (m->body_jntnum[id] != 1 || m->jnt_bodyid[jnt] != id)
      throw std::invalid_argument(what + "needs exactly its own joint");
    if (m->jnt_type[jnt] != expected_mj_type(body.joint))
      throw std::invalid_argument(what + "other joint type");
    if (m->geom_bodyid[map.geom[b]] != id)
      throw std::invalid_argument(what + "geom on another body");
  }
  return map;
}

std::string dof_name(const mjModel* m, int dof) {
  if (dof < 0 || dof >= m->nv) return "";
  const int joint = m->dof_jntid[dof];
  const char* name = mj_id2name(m, mjOBJ_JOINT, joint);
  std::string out = name ? std::string(name) : std::string("joint ") + std::to_string(joint);
  const int type = m->jnt_type[joint];
  if (type == mjJNT_BALL || type == mjJNT_FREE) {
    out += '[';
    out += std::to_string(dof - m->jnt_dofadr[joint]);
    out += ']';
  }
  return out;
}

void pose_to_qpos(const Skeleton& sk, const BodyMap& map, const Pose& pose, double* qpos) {
  for (int b = 0; b < sk.size(); ++b) {
    double* q = qpos + map.qpos_adr[b];
    const Body& body = sk[b];
    switch (body.joint) {
      case JointType::kFree:
        q[0] = pose.root_position.x();
        q[1] = pose.root_position.y();
        q[2] = pose.root_position.z();
        write_quat(pose.rotations[b], q + 3);
        break;
      case JointType::kBall:
        write_quat(pose.rotations[b], q);
        break;
      case JointType::kHinge: {
        // hinge_angle lies in (-2 pi, 2 pi]; q and -q are the same rotation, so wrap
        double angle = hinge_angle(pose.rotations[b], body.hinge_axis);
        if (angle > kPi) angle -= 2.0 * kPi;
        if (angle <= -kPi) angle += 2.0 * kPi;
        q[0] = angle;
        break;
      }
    }
  }
}

Pose qpos_to_pose(const Skeleton& sk, const BodyMap& map, const double* qpos) {
  Pose pose;
  pose.rotations.resize(sk.size());
  for (int b = 0; b < sk.size(); ++b) {
    const double* q = qpos + map.qpos_adr[b];
    const Body& body = sk[b];
    switch (body.joint) {
      case JointType::kFree:
        pose.root_position = Vec3(q[0], q[1], q[2]);
        pose.rotations[b] = read_quat(q + 3);
        break;
      case JointType::kBall:
        pose.rotations[b] = read_quat(q);
        break;
      case JointType::kHinge:
        pose.rotations[b] = hinge_rotation(body.hinge_axis, q[0]);
        break;
    }
  }
  return pose;
}

void pose_to_qpos(const Skeleton& sk, const mjModel* m, const Pose& pose, double* qpos) {
  pose_to_qpos(sk, make_body_map(sk, m), pose, qpos);
}

Pose qpos_to_pose(const Skeleton& sk, const mjModel* m, const double* qpos) {
  return qpos_to_pose(sk, make_body_map(sk, m), qpos);
}

}  // namespace kw
