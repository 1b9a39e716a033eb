// A plugin built against a different plugin API: exports the right symbols
// with a version the kernel must refuse before creating anything.
#include "ovoid/plugin.hpp"

extern "C" {
const int ovoid_api_version_value = OVOID_API_VERSION + 1000;
const ovoid::PluginInfo ovoid_plugin_info_value = {OVOID_API_VERSION + 1000, "drag", "wrong-api", "0",
                                                   "built for another API", nullptr, nullptr, nullptr};
}
BOOST_DLL_ALIAS_SECTIONED(ovoid_api_version_value, ovoid_api_version, ovoid)
BOOST_DLL_ALIAS_SECTIONED(ovoid_plugin_info_value, ovoid_plugin, ovoid)
extern "C" __attribute__((section("ovoid.name.wrong-api"), used)) const char ovoid_plugin_name_section[] = "wrong-api";
