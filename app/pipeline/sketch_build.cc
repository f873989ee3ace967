#include "app/pipeline/sketch_build.h"

#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <sstream>

#include "app/config/scenario.h"
#include "app/pipeline/simulate.h"
#include "app/util/lang.h"
#include "app/util/process.h"
#include "app/util/text.h"

namespace imubench {

namespace fs = std::filesystem;

std::string firmwareBuildDir() {
  const char* env = std::getenv("IMUBENCH_BUILD_DIR");
  return env && *env ? env : IMUBENCH_PIL_BUILD_DIR;
}

std::string sketchCacheDir() {
  const char* env = std::getenv("IMUBENCH_SKETCH_CACHE");
  return env && *env ? env : firmwareBuildDir() + "/firmware/sketches";
}

namespace {

constexpr long long kFlashBytes = 32256;  // the Uno's 32 KB less the 512-byte bootloader (boards.txt upload.maximum_size)
constexpr long long kRamBytes = 2048;     // ATmega328p SRAM (boards.txt upload.maximum_data_size)
constexpr uintmax_t kMaxSourceBytes = 1 << 20;

[[noreturn]] void refuse(const std::string& what) { throw ScenarioError(what); }

// A source file's bytes (LineReader's checks: a regular file, no NUL byte), at most 1 MiB.
std::string readSource(const fs::path& p) {
  InputLimits limits;
  limits.max_bytes = kMaxSourceBytes;
  try {
    return readTextFile(p.string(), msgText("sketch source", "source du sketch"), limits);
  } catch (const TextFileError& e) {
    refuse(e.what());
  }
}

// FNV-1a, 64 bits: a content key for the cache (not a security boundary: the cache is the user's own build folder).
struct Hash {
  uint64_t h = 1469598103934665603ull;
  void add(const std::string& s) {
    for (unsigned char c : s) h = (h ^ c) * 1099511628211ull;
    h = (h ^ 0xff) * 1099511628211ull;  // a separator, so ("ab","c") differs from ("a","bc")
  }
  std::string hex() const {
    char b[17];
    std::snprintf(b, sizeof(b), "%016llx", static_cast<unsigned long long>(h));
    return b;
  }
};

bool hasExt(const fs::path& p, std::initializer_list<const char*> exts) {
  const std::string e = p.extension().string();
  for (const char* x : exts)
    if (e == x) return true;
  return false;
}

std::vector<fs::path> listFiles(const fs::path& dir, bool recursive, std::initializer_list<const char*> exts) {
  std::vector<fs::path> out;
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) return out;
  // A file named like a source is one: a FIFO, a directory or a link to nothing of that name is refused, not skipped
  // (the build would silently differ from the IDE's).
  auto take = [&](const fs::directory_entry& e) {
    if (!hasExt(e.path(), exts)) return;
    try {
      requireRegularFile(e.path().string(), msgText("sketch source", "source du sketch"));
    } catch (const TextFileError& err) {
      refuse(err.what());
    }
    out.push_back(e.path());
  };
  if (recursive)
    for (const auto& e : fs::recursive_directory_iterator(dir, fs::directory_options::skip_permission_denied, ec))
      take(e);
  else
    for (const auto& e : fs::directory_iterator(dir, ec)) take(e);
  std::sort(out.begin(), out.end());
  return out;
}

// --- the build's recipe (tests/firmware/CMakeLists.txt writes it) -----------------------------------------------------

struct Recipe {
  std::string text;  // for the cache keys
  std::string cc, cxx, size;
  std::vector<std::string> flags;      // the Uno's -mmcu, -DF_CPU, -DARDUINO...
  std::vector<std::string> includes;   // the core and the variant
  std::vector<std::string> core;       // the core's objects
  std::vector<std::string> core_libraries;  // the core's libraries folder(s) (Wire, SPI, EEPROM...)
};

const Recipe& recipe() {
  static const Recipe r = [] {
    Recipe r;
    const std::string path = firmwareBuildDir() + "/firmware/arduino/sketch_recipe.txt";
    std::ifstream in(path);
    if (!in)
      throw SimError(path + msgText(": missing (./imubench builds it with the firmware target)",
                                    ": absent (./imubench le construit avec la cible firmware)"));
    std::string line;
    while (std::getline(in, line)) {
      r.text += line + "\n";
      const size_t sp = line.find(' ');
      if (sp == std::string::npos) continue;
      const std::string k = line.substr(0, sp), v = line.substr(sp + 1);
      if (k == "CC") r.cc = v;
      else if (k == "CXX") r.cxx = v;
      else if (k == "SIZE") r.size = v;
      else if (k == "FLAG") r.flags.push_back(v);
      else if (k == "INC") r.includes.push_back(v);
      else if (k == "CORE") r.core.push_back(v);
      else if (k == "LIBS") r.core_libraries.push_back(v);
    }
    if (r.cc.empty() || r.cxx.empty() || r.core.empty())
      throw SimError(path + msgText(": incomplete recipe", ": recette incomplète"));
    return r;
  }();
  return r;
}

// --- the sketch ------------------------------------------------------------------------------------------------------

struct Sketch {
  std::string name;
  fs::path dir;                   // -I for its own headers
  std::vector<fs::path> inos;     // main first, then the other tabs by name
  std::vector<fs::path> sources;  // .cpp, .c, .S beside it (and in src/)
  std::vector<fs::path> headers;  // .h beside it (and in src/), for the cache key and the includes' search
};

Sketch findSketch(const std::string& given) {
  if (given.empty()) refuse(msgText("firmware.sketch: an empty path", "firmware.sketch: un chemin vide"));
  const fs::path p = fs::path(given).lexically_normal();
  struct stat st {};
  if (::stat(p.c_str(), &st) != 0)
    refuse(given + msgText(": no such sketch (expected an .ino file or a sketch folder)",
                           ": sketch introuvable (un fichier .ino ou un dossier de sketch est attendu)"));
  Sketch s;
  fs::path main;
  bool folder = false;
  if (S_ISDIR(st.st_mode)) {
    s.dir = p;
    s.name = (p.filename().empty() ? p.parent_path() : p).filename().string();
    main = s.dir / (s.name + ".ino");
    struct stat m {};
    if (::stat(main.c_str(), &m) != 0 || !S_ISREG(m.st_mode))
      refuse(given +
             msgText(": a sketch folder holds a .ino named like the folder (",
                     ": un dossier de sketch contient un .ino du même nom que lui (") +
             s.name + msgText(".ino), as the Arduino IDE keeps it", ".ino), comme le range l'IDE Arduino"));
    folder = true;
  } else if (S_ISREG(st.st_mode)) {
    if (p.extension() != ".ino")
      refuse(given + msgText(": expected an .ino file or a sketch folder",
                             ": un fichier .ino ou un dossier de sketch est attendu"));
    main = p;
    s.dir = p.has_parent_path() ? p.parent_path() : fs::path(".");
    s.name = p.stem().string();
    // NAME/NAME.ino is a sketch folder (its tabs and sources belong to it); an .ino elsewhere stands alone.
    folder = fs::path(s.dir).lexically_normal().filename() == s.name ||
             (s.dir == "." && fs::current_path().filename() == s.name);
  } else {
    refuse(given + msgText(": not a regular file or a folder", ": ni un fichier ordinaire ni un dossier"));
  }
  s.inos.push_back(main);
  if (folder) {
    for (const auto& f : listFiles(s.dir, false, {".ino", ".pde"}))
      if (f.filename() != main.filename()) s.inos.push_back(f);
    for (const auto& f : listFiles(s.dir, false, {".cpp", ".c", ".S"})) s.sources.push_back(f);
    for (const auto& f : listFiles(s.dir / "src", true, {".cpp", ".c", ".S"})) s.sources.push_back(f);
    for (const auto& f : listFiles(s.dir / "src", true, {".h", ".hpp"})) s.headers.push_back(f);
  }
  for (const auto& f : listFiles(s.dir, false, {".h", ".hpp"})) s.headers.push_back(f);
  return s;
}

// --- libraries -------------------------------------------------------------------------------------------------------

struct Library {
  std::string name;
  fs::path root;
  std::vector<fs::path> include_dirs;  // src/, or the root (and utility/ for the flat layout)
  std::vector<fs::path> sources, headers;
};

Library libraryAt(const fs::path& root, const std::string& name) {
  Library l;
  l.name = name;
  l.root = root;
  std::error_code ec;
  if (fs::is_directory(root / "src", ec)) {  // 1.5 layout: everything under src/
    l.include_dirs = {root / "src"};
    l.sources = listFiles(root / "src", true, {".cpp", ".c", ".S"});
    l.headers = listFiles(root / "src", true, {".h", ".hpp"});
  } else {  // flat layout: the root and utility/
    l.include_dirs = {root};
    l.sources = listFiles(root, false, {".cpp", ".c", ".S"});
    l.headers = listFiles(root, false, {".h", ".hpp"});
    if (fs::is_directory(root / "utility", ec)) {
      l.include_dirs.push_back(root / "utility");
      for (const auto& f : listFiles(root / "utility", false, {".cpp", ".c", ".S"})) l.sources.push_back(f);
      for (const auto& f : listFiles(root / "utility", false, {".h", ".hpp"})) l.headers.push_back(f);
    }
  }
  return l;
}

bool looksLikeLibrary(const fs::path& d) {
  std::error_code ec;
  return fs::exists(d / "library.properties", ec) || fs::is_directory(d / "src", ec) ||
         !listFiles(d, false, {".h", ".hpp"}).empty();
}

// The libraries in the IDE's order of preference: the scenario's, the bench's own, the core's.
std::vector<Library> libraryCatalogue(const std::vector<std::string>& extra) {
  std::vector<Library> out;
  auto addFolderOf = [&](const fs::path& dir) {  // a folder of libraries (~/Arduino/libraries)
    std::error_code ec;
    std::vector<fs::path> subs;
    for (const auto& e : fs::directory_iterator(dir, ec))
      if (e.is_directory(ec) && looksLikeLibrary(e.path())) subs.push_back(e.path());
    std::sort(subs.begin(), subs.end());
    for (const auto& d : subs) out.push_back(libraryAt(d, d.filename().string()));
  };
  for (const auto& e : extra) {
    const fs::path d = fs::path(e).lexically_normal();
    std::error_code ec;
    if (!fs::is_directory(d, ec))
      refuse(e + msgText(": firmware.libraries: not a folder", ": firmware.libraries: n'est pas un dossier"));
    if (looksLikeLibrary(d))
      out.push_back(libraryAt(d, (d.filename().empty() ? d.parent_path() : d).filename().string()));
    else
      addFolderOf(d);
  }
  addFolderOf(fs::path(imubenchHome()) / "libraries");
  out.push_back(libraryAt(fs::path(imubenchHome()) / "estimators", "imubench"));
  for (const auto& d : recipe().core_libraries) addFolderOf(d);
  return out;
}

std::vector<std::string> includesOf(const std::string& text) {
  static const std::regex inc(R"(^[ \t]*#[ \t]*include[ \t]*[<"]([^>"]+)[>"])");
  std::vector<std::string> out;
  std::istringstream in(text);
  std::string line;
  std::smatch m;
  while (std::getline(in, line))
    if (std::regex_search(line, m, inc)) out.push_back(m[1]);
  return out;
}

// The libraries the texts' #includes need, and theirs, in order of first need.
std::vector<const Library*> resolveLibraries(const std::vector<Library>& catalogue, std::vector<std::string> texts,
                                             const std::vector<fs::path>& own_dirs) {
  std::vector<const Library*> used;
  std::set<std::string> seen;
  while (!texts.empty()) {
    const std::string text = texts.back();
    texts.pop_back();
    for (const auto& h : includesOf(text)) {
      if (!seen.insert(h).second) continue;
      std::error_code ec;
      bool own = false;
      for (const auto& d : own_dirs) own |= fs::exists(d / h, ec);
      if (own) continue;
      for (const auto& l : catalogue) {
        bool has = false;
        for (const auto& d : l.include_dirs) has |= fs::exists(d / h, ec);
        if (!has) continue;
        if (std::find(used.begin(), used.end(), &l) == used.end()) {
          used.push_back(&l);
          for (const auto& f : l.sources) texts.push_back(readSource(f));
          for (const auto& f : l.headers) texts.push_back(readSource(f));
        }
        break;
      }
    }
  }
  return used;
}

// --- the .ino files as arduino-builder makes them into one C++ file ---------------------------------------------------

// A path inside a #line directive: backslashes and quotes escaped.
std::string lineName(const std::string& p) {
  std::string o;
  for (char c : p) {
    if (c == '\\' || c == '"') o += '\\';
    o += c;
  }
  return o;
}

struct Line {
  std::string text;
  size_t file, line;  // which .ino, 1-based line
};

// ctags' functions of the merged text: the prototype each needs, and the first definition's line.
struct Prototypes {
  std::vector<std::string> lines;
  size_t first_line = 0;  // 1-based line of the merged text; 0: no function defined
};

std::string field(const std::vector<std::string>& fields, const std::string& key) {
  for (const auto& f : fields)
    if (f.compare(0, key.size() + 1, key + ":") == 0) return f.substr(key.size() + 1);
  return "";
}

Prototypes prototypes(const std::string& merged_path) {
  const ProcessOptions o{"", ProcessOptions::Out::Capture, ProcessOptions::Out::Capture, false, ""};
  const ProcessResult r = runProcess({"ctags", "-u", "--language-force=c++", "-f", "-", "--c++-kinds=svpf",
                                      "--fields=KSTtzns", merged_path},
                                     o);
  if (!r.ok())
    throw SimError(msgText("ctags (universal-ctags, for the sketch's function prototypes) failed: ",
                           "ctags (universal-ctags, pour les prototypes des fonctions du sketch) a échoué : ") +
                   r.describe() + "\n" + r.err);
  struct Tag {
    std::string name, kind, signature, type, pattern;
    size_t line;
    bool scoped;
  };
  std::vector<Tag> tags;
  std::istringstream in(r.out);
  std::string row;
  while (std::getline(in, row)) {
    std::vector<std::string> f;
    size_t a = 0;
    while (true) {
      const size_t b = row.find('\t', a);
      f.push_back(row.substr(a, b == std::string::npos ? std::string::npos : b - a));
      if (b == std::string::npos) break;
      a = b + 1;
    }
    if (f.size() < 4) continue;
    Tag t;
    t.name = f[0];
    t.pattern = f[2];
    t.kind = field(f, "kind");
    t.signature = field(f, "signature");
    t.type = field(f, "typeref");
    t.line = static_cast<size_t>(std::strtoul(field(f, "line").c_str(), nullptr, 10));
    t.scoped = !field(f, "class").empty() || !field(f, "struct").empty() || !field(f, "namespace").empty() ||
               !field(f, "scope").empty() || !field(f, "union").empty();
    tags.push_back(t);
  }
  Prototypes p;
  std::set<std::string> declared;
  for (const auto& t : tags)
    if (t.kind == "prototype") declared.insert(t.name);
  for (const auto& t : tags) {
    if (t.kind != "function" || t.scoped || t.line == 0) continue;
    if (p.first_line == 0 || t.line < p.first_line) p.first_line = t.line;
    // As arduino-builder: none for a function already declared, a template, or one with default arguments.
    if (declared.count(t.name) || t.pattern.find("template") != std::string::npos ||
        t.signature.find('=') != std::string::npos || t.signature.empty())
      continue;
    std::string type = t.type;
    if (type.compare(0, 9, "typename:") == 0) type = type.substr(9);
    else if (const size_t c = type.find(':'); c != std::string::npos) type[c] = ' ';
    if (type.empty()) continue;
    const size_t at = t.pattern.find(t.name);
    const std::string before = t.pattern.substr(0, at == std::string::npos ? 0 : at);
    std::string lead;
    if (before.find("static ") != std::string::npos) lead += "static ";
    if (before.find("inline ") != std::string::npos) lead += "inline ";
    p.lines.push_back(lead + type + " " + t.name + t.signature + ";");
  }
  return p;
}

// The translation unit of the .ino files; `names` are the paths the messages show.
std::string mergeInos(const std::vector<std::string>& texts, const std::vector<std::string>& names,
                      const fs::path& work) {
  std::vector<Line> lines;
  for (size_t f = 0; f < texts.size(); ++f) {
    std::istringstream in(texts[f]);
    std::string l;
    size_t n = 0;
    while (std::getline(in, l)) lines.push_back({l, f, ++n});
  }
  std::string plain;
  for (const auto& l : lines) plain += l.text + "\n";
  const fs::path merged = work / "merged.ino.cpp";
  std::ofstream(merged, std::ios::binary) << plain;
  const Prototypes p = prototypes(merged.string());
  std::string out = "#include <Arduino.h>\n";
  size_t last_file = static_cast<size_t>(-1), expect = 0;
  for (size_t i = 0; i < lines.size(); ++i) {
    const Line& l = lines[i];
    if (i + 1 == p.first_line && !p.lines.empty()) {
      out += "#line " + std::to_string(l.line) + " \"" + lineName(names[l.file]) + "\"\n";
      for (const auto& proto : p.lines) out += proto + "\n";
      last_file = static_cast<size_t>(-1);
    }
    if (l.file != last_file || l.line != expect) {
      out += "#line " + std::to_string(l.line) + " \"" + lineName(names[l.file]) + "\"\n";
      last_file = l.file;
    }
    out += l.text + "\n";
    expect = l.line + 1;
  }
  return out;
}

// --- compiling -------------------------------------------------------------------------------------------------------

std::vector<std::string> compileArgs(const fs::path& src, const fs::path& obj, const std::vector<fs::path>& incs) {
  const Recipe& r = recipe();
  std::vector<std::string> a;
  const std::string ext = src.extension().string();
  if (ext == ".c") {
    a = {r.cc, "-c", "-g", "-Os", "-std=gnu11", "-ffunction-sections", "-fdata-sections"};
  } else if (ext == ".S") {
    a = {r.cc, "-c", "-g", "-x", "assembler-with-cpp"};
  } else {  // as the IDE: gnu++ with -fpermissive (gnu++14: the firmware library is C++14)
    a = {r.cxx, "-c", "-g", "-Os", "-std=gnu++14", "-fpermissive", "-fno-exceptions", "-ffunction-sections",
         "-fdata-sections", "-fno-threadsafe-statics", "-Wno-error=narrowing"};
    if (ext == ".ino") a.insert(a.begin() + 1, {"-x", "c++"});
  }
  a.insert(a.end(), r.flags.begin(), r.flags.end());
  for (const auto& i : incs) a.push_back("-I" + i.string());
  for (const auto& i : r.includes) a.push_back("-I" + i);
  a.push_back(src.string());
  a.push_back("-o");
  a.push_back(obj.string());
  return a;
}

// Runs a compiler or linker; its messages are kept in `log`. False when it failed.
bool tool(const std::vector<std::string>& argv, std::string& log) {
  ProcessOptions o;
  o.out = ProcessOptions::Out::Capture;
  o.err = ProcessOptions::Out::Capture;
  o.err_to_out = true;
  const ProcessResult r = runProcess(argv, o);
  log += r.out;
  return r.ok();
}

std::string objectName(const fs::path& src, size_t i) {
  return std::to_string(i) + "_" + src.filename().string() + ".o";
}

// A folder filled by `fill` in a private place, then renamed into place; a concurrent builder of the same key wins
// the race or loses it harmlessly (the content is the same).
template <class Fill>
void buildOnce(const fs::path& final_dir, Fill fill) {
  std::error_code ec;
  if (fs::exists(final_dir / ".done", ec)) return;
  fs::create_directories(final_dir.parent_path(), ec);
  // Private to this call: the process and a counter (threads of one process build at once: grade, sweep --jobs).
  static std::atomic<unsigned> calls{0};
  const fs::path tmp = final_dir.string() + ".tmp" + std::to_string(::getpid()) + "-" + std::to_string(calls++);
  fs::remove_all(tmp, ec);
  fs::create_directories(tmp);
  try {
    fill(tmp);
    std::ofstream(tmp / ".done") << "ok\n";
  } catch (...) {
    fs::remove_all(tmp, ec);
    throw;
  }
  if (::rename(tmp.c_str(), final_dir.c_str()) != 0) fs::remove_all(tmp, ec);  // another builder was first
}

std::string hashOfFiles(Hash h, const std::vector<fs::path>& files, const fs::path& root) {
  for (const auto& f : files) {
    h.add(f.lexically_relative(root).string());
    h.add(readSource(f));
  }
  return h.hex();
}

void sizes(const std::string& elf, long long& flash, long long& ram) {
  flash = ram = 0;
  ProcessOptions o;
  o.out = ProcessOptions::Out::Capture;
  o.err = ProcessOptions::Out::Capture;
  const ProcessResult r = runProcess({recipe().size, "-A", elf}, o);
  if (!r.ok()) throw SimError("avr-size " + elf + ": " + r.describe());
  std::istringstream in(r.out);
  std::string name;
  long long size = 0, addr = 0;
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream l(line);
    if (!(l >> name >> size >> addr)) continue;
    if (name == ".text" || name == ".data") flash += size;
    if (name == ".data" || name == ".bss" || name == ".noinit") ram += size;
  }
}

std::string thousands(long long v) {
  std::string s = std::to_string(v);
  for (int i = static_cast<int>(s.size()) - 3; i > 0; i -= 3) s.insert(static_cast<size_t>(i), msgText(",", " "));
  return s;
}

}  // namespace

std::vector<std::string> sketchFiles(const std::string& path) {
  const Sketch s = findSketch(path);
  std::vector<std::string> out;
  for (const auto* v : {&s.inos, &s.sources, &s.headers})
    for (const auto& f : *v) out.push_back(f.string());
  return out;
}

SketchBuild buildSketch(const std::string& path, const std::vector<std::string>& extra_libraries) {
  const auto t0 = std::chrono::steady_clock::now();
  const Sketch sk = findSketch(path);
  const Recipe& r = recipe();
  SketchBuild b;
  b.name = sk.name;
  b.main_ino = sk.inos.front().string();

  std::vector<std::string> texts, names;
  for (const auto& f : sk.inos) {
    texts.push_back(readSource(f));
    names.push_back(f.string());
  }
  std::vector<std::string> scan = texts;
  for (const auto* v : {&sk.sources, &sk.headers})
    for (const auto& f : *v) scan.push_back(readSource(f));
  const std::vector<Library> catalogue = libraryCatalogue(extra_libraries);
  const std::vector<const Library*> libs = resolveLibraries(catalogue, scan, {sk.dir, sk.dir / "src"});

  // Every library's objects, cached under the hash of its files, the headers of the libraries it may include, and
  // the recipe.
  const fs::path cache = sketchCacheDir();
  std::vector<fs::path> incs = {sk.dir};
  for (const Library* l : libs) incs.insert(incs.end(), l->include_dirs.begin(), l->include_dirs.end());
  std::vector<std::string> objects;
  Hash all;
  all.add(r.text);
  for (const Library* l : libs) {
    b.libraries.push_back(l->name);
    Hash h;
    h.add(r.text);
    for (const Library* o : libs) h.add(o->root.string());
    std::vector<fs::path> files = l->sources;
    files.insert(files.end(), l->headers.begin(), l->headers.end());
    for (const Library* o : libs)
      if (o != l) files.insert(files.end(), o->headers.begin(), o->headers.end());
    const std::string key = hashOfFiles(h, files, fs::path("/"));
    all.add(key);
    const fs::path dir = cache / "lib" / (l->name + "-" + key);
    buildOnce(dir, [&](const fs::path& tmp) {
      std::string log;
      for (size_t i = 0; i < l->sources.size(); ++i)
        if (!tool(compileArgs(l->sources[i], tmp / objectName(l->sources[i], i), incs), log))
          refuse(path + msgText(": the library ", ": la bibliothèque ") + l->name + " (" + l->root.string() +
                 msgText(") does not compile:\n", ") ne compile pas :\n") + log);
    });
    for (size_t i = 0; i < l->sources.size(); ++i) objects.push_back((dir / objectName(l->sources[i], i)).string());
  }

  // The sketch itself, by the hash of its files (their names as the messages show them) and its libraries'.
  for (size_t i = 0; i < texts.size(); ++i) {
    all.add(names[i]);
    all.add(texts[i]);
  }
  std::vector<fs::path> own = sk.sources;
  own.insert(own.end(), sk.headers.begin(), sk.headers.end());
  const std::string key = hashOfFiles(all, own, fs::path("/"));
  const fs::path dir = cache / ("sketch-" + key);
  const fs::path elf = dir / (sk.name + ".elf");
  std::error_code ec;
  b.cached = fs::exists(dir / ".done", ec);
  buildOnce(dir, [&](const fs::path& tmp) {
    std::string log;
    const fs::path merged = tmp / (sk.name + ".ino.cpp");
    std::ofstream(merged, std::ios::binary) << mergeInos(texts, names, tmp);
    std::vector<std::string> objs;
    bool ok = tool(compileArgs(merged, tmp / "sketch.o", incs), log);
    objs.push_back((tmp / "sketch.o").string());
    for (size_t i = 0; i < sk.sources.size(); ++i) {
      const fs::path o = tmp / objectName(sk.sources[i], i);
      ok = tool(compileArgs(sk.sources[i], o, incs), log) && ok;
      objs.push_back(o.string());
    }
    if (!ok)
      refuse(path +
             msgText(": the sketch does not compile for the Arduino Uno:\n",
                     ": le sketch ne compile pas pour "
                     "l'Arduino Uno :\n") +
             log);
    std::vector<std::string> ld = {r.cc, "-Os", "-g", "-Wl,--gc-sections", "-mmcu=atmega328p", "-o",
                                   (tmp / (sk.name + ".elf")).string()};
    ld.insert(ld.end(), objs.begin(), objs.end());
    ld.insert(ld.end(), objects.begin(), objects.end());
    ld.insert(ld.end(), r.core.begin(), r.core.end());
    ld.push_back("-lm");
    if (!tool(ld, log)) {
      // The linker script's regions: `text' is the flash, `data' the SRAM (.data, .bss).
      std::string fit;
      if (log.find("region `text'") != std::string::npos)
        fit = "\n" + b.main_ino +
              msgText(": error: the sketch does not fit in ", ": erreur : le sketch ne tient pas dans ") +
              thousands(kFlashBytes) +
              msgText(" bytes of flash (the Arduino IDE's \"Sketch too big\")",
                      " octets de flash (le « Sketch too big » de l'IDE Arduino)");
      else if (log.find("region `data'") != std::string::npos)
        fit = "\n" + b.main_ino +
              msgText(": error: the sketch does not fit in ", ": erreur : le sketch ne tient pas dans ") +
              thousands(kRamBytes) +
              msgText(" bytes of RAM: its global variables are too big (the Arduino IDE's \"Not enough memory\")",
                      " octets de RAM : ses variables globales sont trop grosses (le « Not enough memory » de l'IDE "
                      "Arduino)");
      refuse(path +
             msgText(": the sketch does not link for the Arduino Uno:\n",
                     ": l'édition de liens du sketch échoue pour l'Arduino Uno :\n") +
             log + fit);
    }
    long long flash = 0, ram = 0;
    sizes((tmp / (sk.name + ".elf")).string(), flash, ram);
    if (flash > kFlashBytes)
      refuse(b.main_ino + msgText(": error: the sketch does not fit in ", ": erreur : le sketch ne tient pas dans ") +
             thousands(kFlashBytes) + msgText(" bytes of flash: it uses ", " octets de flash : il en utilise ") +
             thousands(flash) +
             msgText(" (program storage space; the Arduino IDE's \"Sketch too big\")",
                     " (espace de stockage du programme ; le « Sketch too big » de l'IDE Arduino)"));
    if (ram > kRamBytes)
      refuse(
          b.main_ino + msgText(": error: the sketch does not fit in ", ": erreur : le sketch ne tient pas dans ") +
          thousands(kRamBytes) +
          msgText(" bytes of RAM: its global variables use ", " octets de RAM : ses variables globales en utilisent ") +
          thousands(ram) +
          msgText(" (the Arduino IDE's \"Not enough memory\")", " (le « Not enough memory » de l'IDE Arduino)"));
    std::ofstream(tmp / "size.txt") << flash << " " << ram << "\n";
  });
  std::ifstream sz(dir / "size.txt");
  sz >> b.flash_bytes >> b.ram_bytes;
  b.elf = elf.string();
  b.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return b;
}

}  // namespace imubench
