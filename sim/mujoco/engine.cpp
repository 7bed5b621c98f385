#include "sim/mujoco/engine.hpp"

#include <mujoco/mujoco.h>

#include <cstring>
#include <stdexcept>

#include "sim/mujoco/engine_messages.hpp"

namespace stance::sim::mujoco {

namespace {

mjModel* compile(const std::string& mjcf) {
  install_engine_message_handlers();
  auto vfs = std::make_unique<mjVFS>();
  mj_defaultVFS(vfs.get());
  const char* name = "subject.xml";
  if (mj_makeEmptyFileVFS(vfs.get(), name, static_cast<int>(mjcf.size())) != 0) {
    throw std::runtime_error("3-D subject: MuJoCo's virtual file system refused the model");
  }
  std::memcpy(vfs->filedata[mj_findFileVFS(vfs.get(), name)], mjcf.data(), mjcf.size());
  char error[1000] = "";
  mjModel* m = mj_loadXML(name, vfs.get(), error, sizeof error);
  mj_deleteFileVFS(vfs.get(), name);
  if (m == nullptr) {
    throw std::invalid_argument(std::string("3-D subject: MuJoCo refused the generated model: ") +
                                error);
  }
  return m;
}

int root_body(const mjModel* m) {
  const int id = mj_name2id(m, mjOBJ_BODY, "pelvis");
  if (id < 0) throw std::logic_error("3-D subject: the model has no pelvis");
  return id;
}

}  // namespace

Engine::Engine(const std::string& mjcf)
    : shared_model_(compile(mjcf), [](mjModel* m) { mj_deleteModel(m); }) {
  model = shared_model_.get();
  data = mj_makeData(model);
  if (data == nullptr) throw std::runtime_error("3-D subject: MuJoCo could not allocate its data");
  weld_wrench_ = std::make_unique<WeldWrench>(model, root_body(model));
}

Engine::Engine(const Engine& other)
    : model(other.model),
      shared_model_(other.shared_model_),
      weld_wrench_(std::make_unique<WeldWrench>(other.model, root_body(other.model))) {
  data = mj_makeData(model);
  if (data == nullptr) throw std::runtime_error("3-D subject: MuJoCo could not allocate its data");
  mj_copyData(data, model, other.data);
}

Engine::~Engine() { mj_deleteData(data); }

}  // namespace stance::sim::mujoco
