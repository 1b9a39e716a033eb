// Plugin discovery and refusal: what the registry loads, what it refuses and
// the words it uses.
#include <gtest/gtest.h>

#include "ovoid/contact.hpp"
#include "ovoid_testing.hpp"
#include "plugins/registry.hpp"

using namespace ovoid;

namespace {
std::string bad_dir() { return OVOID_BAD_PLUGIN_DIR; }

std::string refusal(const std::string& name) {
  PluginRegistry r({bad_dir()});
  try {
    r.require_any(name, "test");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST(Plugins, BuildPluginFolderIsFoundByName) {
  PluginRegistry r({ovoid::testing::plugin_dir()});
  const PluginEntry& e = r.require("contact", "hertz-mindlin", "test");
  EXPECT_EQ(e.kind, "contact");
  EXPECT_NE(e.file.find("ovoid-hertz-mindlin.so"), std::string::npos);
  EXPECT_FALSE(e.params.empty());
}

TEST(Plugins, WrongApiVersionIsRefusedNamingBothVersions) {
  const std::string msg = refusal("wrong-api");
  EXPECT_NE(msg.find("ovoid-wrong-api.so"), std::string::npos) << msg;
  EXPECT_NE(msg.find("API " + std::to_string(OVOID_API_VERSION + 1000)), std::string::npos) << msg;
  EXPECT_NE(msg.find("this ovoid has API " + std::to_string(OVOID_API_VERSION)), std::string::npos) << msg;
}

TEST(Plugins, LibraryWithoutFactoryIsRefused) {
  const std::string msg = refusal("no-factory");
  EXPECT_NE(msg.find("not an ovoid plugin"), std::string::npos) << msg;
  EXPECT_NE(msg.find("ovoid_plugin"), std::string::npos) << msg;
}

TEST(Plugins, LibraryThatFailsToLoadIsRefusedWithTheLoaderMessage) {
  const std::string msg = refusal("unresolved");
  EXPECT_NE(msg.find("failed to load"), std::string::npos) << msg;
  EXPECT_NE(msg.find("ovoid_symbol_that_does_not_exist"), std::string::npos) << msg;
}

// Its code would abort the test if it ran: the name is read from the file.
TEST(Plugins, MisnamedLibraryIsRefusedBeforeAnyOfItsCodeRuns) {
  const std::string msg = refusal("misnamed");
  EXPECT_NE(msg.find("declares the name 'other-name'"), std::string::npos) << msg;
  EXPECT_NE(msg.find("rename the file to ovoid-other-name.so"), std::string::npos) << msg;
}

TEST(Plugins, TextFileNamedLikeAPluginIsRefused) {
  const std::string msg = refusal("not-a-library");
  EXPECT_NE(msg.find("cannot be read as a shared library"), std::string::npos) << msg;
}

TEST(Plugins, LoadAllListsGoodOnesAndRefusesBadOnes) {
  PluginRegistry r({bad_dir(), ovoid::testing::plugin_dir()});
  r.load_all();
  EXPECT_EQ(r.problems().size(), 5u);
  bool found = false;
  for (const auto* e : r.entries()) found = found || e->name == "hertz-mindlin";
  EXPECT_TRUE(found);
}

TEST(Plugins, MisspeltNameGetsTheNearestSuggested) {
  PluginRegistry r({ovoid::testing::plugin_dir()});
  try {
    r.require("contact", "hertz-mindlun", "run.ini [contact] model");
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("run.ini [contact] model"), std::string::npos) << msg;
    EXPECT_NE(msg.find("did you mean 'hertz-mindlin'"), std::string::npos) << msg;
  }
}

TEST(Plugins, WrongKindIsNamed) {
  PluginRegistry r({ovoid::testing::plugin_dir()});
  try {
    r.require("drag", "hertz-mindlin", "run.ini [drag] model");
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("is a contact plugin, not a drag plugin"), std::string::npos) << e.what();
  }
}

TEST(Plugins, CreatedObjectHasTheInterfaceOfItsKind) {
  auto m = ovoid::testing::make_plugin<ContactModel>("contact", "hertz-mindlin");
  ASSERT_TRUE(m);
  EXPECT_GE(m->history_width(), 3);
}

TEST(Plugins, EnvironmentPathComesAfterCommandLineAndBeforeBuild) {
  setenv("OVOID_PLUGIN_PATH", "/tmp/a:/tmp/b", 1);
  const auto dirs = PluginRegistry::search_path({"/cli"});
  unsetenv("OVOID_PLUGIN_PATH");
  ASSERT_GE(dirs.size(), 4u);
  EXPECT_EQ(dirs[0], "/cli");
  EXPECT_EQ(dirs[1], "/tmp/a");
  EXPECT_EQ(dirs[2], "/tmp/b");
  EXPECT_NE(dirs[3].find("ovoid/plugins"), std::string::npos);
  for (const auto& d : dirs) EXPECT_NE(d, ".");
}
