// Loading from disk and hot reload: directories expand to their .fgr files, unreadable files
// are diagnostics, the watcher notices edits, additions and removals, and a reload sees them.
#include <gtest/gtest.h>

#include <unistd.h>

#include <fstream>

#include "grammar/library.hpp"

namespace polis::grammar {
namespace {

struct TempDir {
  std::filesystem::path path = std::filesystem::temp_directory_path() / ("polis-grammar-" + std::to_string(getpid()));
  TempDir() {
    std::filesystem::remove_all(path);
    std::filesystem::create_directories(path);
  }
  ~TempDir() { std::filesystem::remove_all(path); }
  void write(const std::string& name, const std::string& text) const {
    std::ofstream(path / name, std::ios::binary) << text;
  }
  void touchLater(const std::string& name, int seconds) const {
    std::filesystem::last_write_time(path / name, std::filesystem::last_write_time(path / name) + std::chrono::seconds(seconds));
  }
};

std::string grammarText(const std::string& name, const std::string& terminal) {
  return "grammar " + name + " for other { F -> " + terminal + " terminal " + terminal + " { material wall; } }\n";
}

TEST(Reload, DirectoryLoadsEveryFgrInNameOrder) {
  TempDir dir;
  dir.write("b.fgr", grammarText("second", "B"));
  dir.write("a.fgr", grammarText("first", "A"));
  dir.write("notes.txt", "not a grammar");
  const auto r = loadLibrary({dir.path});
  ASSERT_TRUE(r.ok) << formatDiagnostics(r.diagnostics);
  ASSERT_EQ(r.library.grammars.size(), 2u);
  EXPECT_EQ(r.library.grammars[0].ir.name, "first");
  EXPECT_EQ(*r.library.grammarIdByName("second"), 1u);
  EXPECT_FALSE(r.library.grammarIdByName("third"));
  // Both list `other`: the first wins, with a warning.
  EXPECT_EQ(r.library.grammarForClass(BuildingClass::Other), 0u);
  EXPECT_EQ(r.diagnostics.size(), 1u);
}

TEST(Reload, MissingFileIsADiagnostic) {
  const auto r = loadLibrary({"/nonexistent/facades.fgr"});
  EXPECT_FALSE(r.ok);
  ASSERT_FALSE(r.diagnostics.empty());
  EXPECT_EQ(formatDiagnostic(r.diagnostics[0]), "/nonexistent/facades.fgr: error: cannot read file");
}

TEST(Reload, WatcherSeesEditsAdditionsAndRemovals) {
  TempDir dir;
  dir.write("a.fgr", grammarText("g", "A"));
  LibraryWatcher watcher({dir.path});
  EXPECT_FALSE(watcher.changed());
  dir.write("a.fgr", grammarText("g", "Edited"));
  dir.touchLater("a.fgr", 5);  // mtime granularity must not hide the edit
  EXPECT_TRUE(watcher.changed());
  EXPECT_FALSE(watcher.changed());
  const auto r = loadLibrary({dir.path});
  ASSERT_TRUE(r.ok);
  EXPECT_EQ(r.library.terminals[1].name, "Edited");
  dir.write("b.fgr", grammarText("h", "B"));
  EXPECT_TRUE(watcher.changed());
  std::filesystem::remove(dir.path / "b.fgr");
  EXPECT_TRUE(watcher.changed());
  EXPECT_FALSE(watcher.changed());
}

TEST(Reload, FailedGrammarsKeepTerminalIdsDense) {
  const auto r = compileSources({{"x.fgr", grammarText("ok1", "A") + "grammar bad { F -> Missing terminal T { material wall; } }\n" +
                                               grammarText("ok2", "B")}});
  EXPECT_FALSE(r.ok);
  ASSERT_EQ(r.library.grammars.size(), 2u);
  ASSERT_EQ(r.library.terminals.size(), 3u);
  EXPECT_EQ(r.library.terminals[2].name, "B");
  EXPECT_EQ(r.library.terminals[2].grammar, 1u);
}

}  // namespace
}  // namespace polis::grammar
