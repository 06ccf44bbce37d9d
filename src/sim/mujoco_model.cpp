#include "glissade/sim/mujoco_model.hpp"

#include <cstring>
#include <mutex>

#include <mujoco/mujoco.h>

namespace glissade {

namespace {

// A virtual file system holding one file; mjVFS is a few MB, so it lives on the heap.
class SingleFileVfs {
 public:
  SingleFileVfs(const std::string& name, const std::string& contents) : vfs_(std::make_unique<mjVFS>()) {
    mj_defaultVFS(vfs_.get());
    if (name.size() >= mjMAXVFSNAME) throw MujocoLoadError("MuJoCo: file name too long: '" + name + "'");
    if (mj_makeEmptyFileVFS(vfs_.get(), name.c_str(), static_cast<int>(contents.size())) != 0)
      throw MujocoLoadError("MuJoCo: could not create the virtual file '" + name + "'");
    const int index = mj_findFileVFS(vfs_.get(), name.c_str());
    std::memcpy(vfs_->filedata[index], contents.data(), contents.size());
  }
  SingleFileVfs(const SingleFileVfs&) = delete;
  SingleFileVfs& operator=(const SingleFileVfs&) = delete;
  ~SingleFileVfs() { mj_deleteVFS(vfs_.get()); }

  const mjVFS* get() const { return vfs_.get(); }

 private:
  std::unique_ptr<mjVFS> vfs_;
};

// MuJoCo's default warning handler prints the warning and appends it to MUJOCO_LOG.TXT in the
// working directory. glissade detects the same trouble itself (a plant whose state is no longer
// finite stops the run, which says so), so the handler is replaced, once, by one that drops it:
// no file appears where the user runs the command.
void dropMujocoWarnings() {
  static std::once_flag once;
  std::call_once(once, [] { mju_user_warning = [](const char*) {}; });
}

}  // namespace

std::string mujocoVersion() { return mj_versionString(); }

void MujocoModel::ModelDeleter::operator()(mjModel* m) const { mj_deleteModel(m); }
void MujocoModel::DataDeleter::operator()(mjData* d) const { mj_deleteData(d); }

MujocoModel::MujocoModel(std::unique_ptr<mjModel, ModelDeleter> model, std::unique_ptr<mjData, DataDeleter> data)
    : model_(std::move(model)), data_(std::move(data)) {}
MujocoModel::MujocoModel(MujocoModel&&) noexcept = default;
MujocoModel& MujocoModel::operator=(MujocoModel&&) noexcept = default;
MujocoModel::~MujocoModel() = default;

MujocoModel MujocoModel::fromXml(const std::string& xml, const std::string& name) {
  dropMujocoWarnings();
  const SingleFileVfs vfs(name, xml);
  char error[1024] = "";
  std::unique_ptr<mjModel, ModelDeleter> model(mj_loadXML(name.c_str(), vfs.get(), error, sizeof error));
  if (!model) throw MujocoLoadError("MuJoCo rejected '" + name + "': " + error);
  std::unique_ptr<mjData, DataDeleter> data(mj_makeData(model.get()));
  if (!data) throw MujocoLoadError("MuJoCo could not allocate the data of '" + name + "'");
  return MujocoModel(std::move(model), std::move(data));
}

}  // namespace glissade
