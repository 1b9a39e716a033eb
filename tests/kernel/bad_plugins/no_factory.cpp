// A library that claims the API version but exports no factory.
#include "ovoid/plugin.hpp"

extern "C" {
const int ovoid_api_version_value = OVOID_API_VERSION;
}
BOOST_DLL_ALIAS_SECTIONED(ovoid_api_version_value, ovoid_api_version, ovoid)
extern "C" __attribute__((section("ovoid.name.no-factory"), used)) const char ovoid_plugin_name_section[] = "no-factory";
