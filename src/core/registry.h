// Plugin registries: one per kind (camera, sampler, shape, ...). A plugin is one .cpp file
// that registers itself with a static `Registrar`; modules are CMake OBJECT libraries, so the
// linker keeps every plugin. Scenes pick plugins by name; `entropic --list-plugins` prints them.
#pragma once

#include <fmt/format.h>

#include <functional>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/error.h"
#include "core/memory.h"
#include "core/param_dict.h"

namespace entropic {

// The kind-independent part of a registry: names, schemas and aliases, for listing.
class RegistryBase {
 public:
  // `common_params` are declared for every plugin of the kind besides its own (the caller
  // reads them; the plugin ignores them).
  explicit RegistryBase(std::string kind, std::vector<ParamSpec> common_params = {});
  virtual ~RegistryBase() = default;
  const std::string& kind() const { return kind_; }
  const PluginInfo* info(const std::string& name) const;  // follows aliases; null if unknown
  std::vector<const PluginInfo*> infos() const;           // sorted by name
  std::string names() const;                               // "a, b, c" for error messages
  void add_alias(const std::string& alias, const std::string& name);
  const std::map<std::string, std::string>& aliases() const { return aliases_; }

  // Every registry of the program, by kind, in registration order.
  static const std::vector<RegistryBase*>& all();

 protected:
  void add_info(PluginInfo info);
  // The canonical name, or throws "unknown <kind> 'x'; available: ...".
  const std::string& resolve(const std::string& name, const FileLoc& loc) const;

 private:
  std::string kind_;
  std::vector<ParamSpec> common_params_;
  std::map<std::string, PluginInfo> infos_;
  std::map<std::string, std::string> aliases_;
};

// `Product` is what a factory returns (typically a std::shared_ptr or a vector of them), and
// `Context` carries what the scene builder knows beyond the parameters (transform, textures).
template <typename Product, typename Context>
class Registry : public RegistryBase {
 public:
  using Factory = std::function<Product(const ParamDict&, const Context&)>;
  using RegistryBase::RegistryBase;

  void add(PluginInfo info, Factory factory) {
    info.kind = kind();
    std::string name = info.name;
    add_info(std::move(info));
    factories_[name] = std::move(factory);
  }

  // Creates plugin `name`, then reports any parameter the plugin did not read, so that no
  // plugin can forget to. Unknown names list the valid ones.
  Product create(const std::string& name, const ParamDict& params, const Context& ctx,
                 const FileLoc& loc) const {
    const std::string& canonical = resolve(name, loc);
    params.bind_schema(info(canonical));
    Product product =
        reporting_out_of_memory(loc, fmt::format("creating {} '{}'", kind(), canonical),
                                [&] { return factories_.at(canonical)(params, ctx); });
    params.report_unused();
    params.bind_schema(nullptr);
    return product;
  }

 private:
  std::map<std::string, Factory> factories_;
};

// Registers one plugin at static-initialisation time: `static Registrar<R> reg(registry(), ...)`.
struct Registrar {
  template <typename R, typename F>
  Registrar(R& registry, PluginInfo info, F&& factory) {
    registry.add(std::move(info), std::forward<F>(factory));
  }
};

// Registers another name for a plugin: `static AliasRegistrar a(registry(), "alias", "name")`.
struct AliasRegistrar {
  AliasRegistrar(RegistryBase& registry, const std::string& alias, const std::string& name) {
    registry.add_alias(alias, name);
  }
};

}  // namespace entropic
