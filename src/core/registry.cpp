#include "core/registry.h"

#include <algorithm>

namespace entropic {

namespace {
std::vector<RegistryBase*>& registries() {
  static std::vector<RegistryBase*> all;
  return all;
}
}  // namespace

RegistryBase::RegistryBase(std::string kind, std::vector<ParamSpec> common_params)
    : kind_(std::move(kind)), common_params_(std::move(common_params)) {
  registries().push_back(this);
}

const std::vector<RegistryBase*>& RegistryBase::all() { return registries(); }

void RegistryBase::add_info(PluginInfo info) {
  info.params.insert(info.params.end(), common_params_.begin(), common_params_.end());
  std::string name = info.name;
  infos_[name] = std::move(info);
}

void RegistryBase::add_alias(const std::string& alias, const std::string& name) {
  aliases_[alias] = name;
}

const PluginInfo* RegistryBase::info(const std::string& name) const {
  auto alias = aliases_.find(name);
  auto it = infos_.find(alias == aliases_.end() ? name : alias->second);
  return it == infos_.end() ? nullptr : &it->second;
}

std::vector<const PluginInfo*> RegistryBase::infos() const {
  std::vector<const PluginInfo*> r;
  for (const auto& [name, info] : infos_) r.push_back(&info);
  return r;
}

std::string RegistryBase::names() const {
  std::vector<std::string> n;
  for (const auto& [name, info] : infos_) n.push_back(name);
  return fmt::format("{}", fmt::join(n, ", "));
}

const std::string& RegistryBase::resolve(const std::string& name, const FileLoc& loc) const {
  const PluginInfo* i = info(name);
  if (!i) throw_error(loc, "unknown {} '{}'; available: {}", kind_, name, names());
  return i->name;
}

}  // namespace entropic
