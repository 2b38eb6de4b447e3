#include "vtkAnimationPageWriter.h"

#include "ArticulateAlgorithmErrors.h"
#include "ArticulateAtomicFile.h"
#include "PhonemeSegmentFormats.h"
#include "vtkObjectFactory.h"

#include <nlohmann/json.hpp>

#include <cstdlib>
#include <dlfcn.h>
#include <fstream>
#include <map>
#include <regex>
#include <stdexcept>
#include <vector>

vtkStandardNewMacro(vtkAnimationPageWriter);

namespace
{
// The modules the page imports, by the names three's documentation uses,
// and their files in three's npm package.
const std::pair<const char*, const char*> EntryModules[] = { { "three", "build/three.module.js" },
  { "three/addons/loaders/GLTFLoader.js", "examples/jsm/loaders/GLTFLoader.js" } };

std::string Base64(const std::string& bytes)
{
  static const char table[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  std::size_t i = 0;
  for (; i + 2 < bytes.size(); i += 3)
  {
    const unsigned v = (static_cast<unsigned char>(bytes[i]) << 16) | (static_cast<unsigned char>(bytes[i + 1]) << 8) |
      static_cast<unsigned char>(bytes[i + 2]);
    out += table[v >> 18];
    out += table[(v >> 12) & 63];
    out += table[(v >> 6) & 63];
    out += table[v & 63];
  }
  if (i < bytes.size())
  {
    const unsigned v = (static_cast<unsigned char>(bytes[i]) << 16) |
      (i + 1 < bytes.size() ? static_cast<unsigned char>(bytes[i + 1]) << 8 : 0);
    out += table[v >> 18];
    out += table[(v >> 12) & 63];
    out += i + 1 < bytes.size() ? table[(v >> 6) & 63] : '=';
    out += '=';
  }
  return out;
}

std::string EscapeHTML(const std::string& text)
{
  std::string out;
  for (char c : text)
  {
    switch (c)
    {
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '&': out += "&amp;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

/// "a/b/../c.js" -> "a/c.js".
std::string Normalize(const std::string& path)
{
  std::vector<std::string> parts;
  std::size_t at = 0;
  while (at <= path.size())
  {
    const std::size_t slash = path.find('/', at);
    const std::string part = path.substr(at, slash == std::string::npos ? std::string::npos : slash - at);
    if (part == "..")
    {
      if (!parts.empty())
      {
        parts.pop_back();
      }
    }
    else if (!part.empty() && part != ".")
    {
      parts.push_back(part);
    }
    if (slash == std::string::npos)
    {
      break;
    }
    at = slash + 1;
  }
  std::string out;
  for (const std::string& p : parts)
  {
    out += (out.empty() ? "" : "/") + p;
  }
  return out;
}

/**
 * three's ES modules, each under a bare name of an import map: relative
 * imports (`from './three.core.js'`) become the bare name of their file,
 * so that the modules work from data: URLs.
 */
class ModuleBundle
{
public:
  explicit ModuleBundle(std::string root)
    : Root(std::move(root))
  {
  }

  void Add(const std::string& name, const std::string& file)
  {
    if (this->Files.count(file))
    {
      return;
    }
    this->Files[file] = name;
    std::string text;
    try
    {
      text = articulate::ReadFileBytes(this->Root + "/" + file);
    }
    catch (const std::exception&)
    {
      throw std::runtime_error(this->Root + ": three.js has no " + file +
        " (is it three's npm package? Utilities/setup.sh installs it)");
    }
    static const std::regex relative(R"((from\s*|import\s*)(['"])(\.\.?/[^'"]+)\2)");
    std::string rewritten;
    std::size_t last = 0;
    const std::string folder = file.substr(0, file.rfind('/') + 1);
    for (auto it = std::sregex_iterator(text.begin(), text.end(), relative); it != std::sregex_iterator(); ++it)
    {
      const std::smatch& m = *it;
      const std::string target = Normalize(folder + m[3].str());
      const std::string bare = "three/" + target;
      rewritten += text.substr(last, m.position(0) - last) + m[1].str() + m[2].str() + bare + m[2].str();
      last = m.position(0) + m.length(0);
      this->Pending.emplace_back(bare, target);
    }
    rewritten += text.substr(last);
    this->Texts[name] = rewritten;
    while (!this->Pending.empty())
    {
      const auto next = this->Pending.back();
      this->Pending.pop_back();
      this->Add(next.first, next.second);
    }
  }

  std::string ImportMap() const
  {
    nlohmann::json imports;
    for (const auto& module : this->Texts)
    {
      imports[module.first] = "data:text/javascript;base64," + Base64(module.second);
    }
    return nlohmann::json{ { "imports", imports } }.dump();
  }

private:
  std::string Root;
  std::map<std::string, std::string> Files; // file -> name
  std::map<std::string, std::string> Texts; // name -> rewritten text
  std::vector<std::pair<std::string, std::string>> Pending;
};

std::string AudioType(const std::string& file)
{
  const std::size_t dot = file.rfind('.');
  std::string extension = dot == std::string::npos ? "" : file.substr(dot + 1);
  for (char& c : extension)
  {
    c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  }
  return extension == "ogg" ? "audio/ogg" : extension == "flac" ? "audio/flac"
    : extension == "mp3"                    ? "audio/mpeg"
                                            : "audio/wav";
}

// The page: the player around three.js (its script runs as an ES module).
constexpr const char* PageHead = R"(<!DOCTYPE html>
<html lang="en">
<head>
<meta charset="utf-8">
<meta name="generator" content="Articulate">
<title>@TITLE@</title>
<style>
body { margin: 0; background: #1f1f24; color: #ddd; font: 14px sans-serif; overflow: hidden; }
#view { position: absolute; top: 0; left: 0; right: 0; bottom: 44px; }
#bar { position: absolute; left: 0; right: 0; bottom: 0; height: 44px; display: flex; align-items: center;
  gap: 12px; padding: 0 12px; background: #2a2a31; }
#scrub { flex: 1; }
#status { font-size: 12px; color: #999; }
</style>
<script type="importmap">@IMPORTMAP@</script>
</head>
<body>
<div id="view"></div>
<div id="bar"><button id="play">Play</button><input id="scrub" type="range" min="0" max="1" step="0.01" value="0">
<span id="time">0.00 s</span><span id="status">loading</span></div>
)";

constexpr const char* PageScript = R"(<script type="module">
import * as THREE from 'three';
import { GLTFLoader } from 'three/addons/loaders/GLTFLoader.js';
const status = document.getElementById('status');
const fail = (e) => { status.textContent = 'error: ' + (e && e.message ? e.message : e); };
window.addEventListener('error', (e) => fail(e.message));
window.addEventListener('unhandledrejection', (e) => fail(e.reason));
const audio = document.getElementById('audio');
const view = document.getElementById('view');
const play = document.getElementById('play');
const scrub = document.getElementById('scrub');
const clock = document.getElementById('time');
const bytes = Uint8Array.from(atob(document.getElementById('glb').textContent.trim()), (c) => c.charCodeAt(0));
const renderer = new THREE.WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
renderer.setPixelRatio(window.devicePixelRatio);
view.appendChild(renderer.domElement);
const scene = new THREE.Scene();
scene.background = new THREE.Color(0x1f1f24);
scene.add(new THREE.HemisphereLight(0xffffff, 0x404048, 1.2));
const key = new THREE.DirectionalLight(0xffffff, 1.8);
scene.add(key);
const camera = new THREE.PerspectiveCamera(20, 1, 0.01, 100);
let mixer = null, duration = 0, playing = false, started = 0, offset = 0;
// The audio's clock drives the face; without audio, the page's.
const now = () => audio ? audio.currentTime : (playing ? offset + (performance.now() - started) / 1000 : offset);
const seek = (t) => { if (audio) { audio.currentTime = t; } else { offset = t; started = performance.now(); } };
function resize() {
  const w = view.clientWidth, h = view.clientHeight;
  renderer.setSize(w, h);
  camera.aspect = w / h;
  camera.updateProjectionMatrix();
}
window.addEventListener('resize', resize);
function frame() {
  const t = Math.min(now(), duration);
  if (playing && t >= duration) { playing = false; play.textContent = 'Play'; offset = duration; }
  if (mixer) mixer.setTime(t);
  scrub.value = t;
  clock.textContent = t.toFixed(2) + ' s';
  renderer.render(scene, camera);
  requestAnimationFrame(frame);
}
play.addEventListener('click', () => {
  if (playing) {
    playing = false;
    if (audio) audio.pause(); else offset = now();
    play.textContent = 'Play';
  } else {
    if (now() >= duration) seek(0);
    playing = true;
    if (audio) audio.play(); else started = performance.now();
    play.textContent = 'Pause';
  }
});
scrub.addEventListener('input', () => seek(parseFloat(scrub.value)));
if (audio) audio.addEventListener('ended', () => { playing = false; play.textContent = 'Play'; });
new GLTFLoader().parse(bytes.buffer, '', (gltf) => {
  scene.add(gltf.scene);
  const box = new THREE.Box3().setFromObject(gltf.scene);
  const centre = box.getCenter(new THREE.Vector3());
  const size = box.getSize(new THREE.Vector3());
  const distance = 0.65 * Math.max(size.x, size.y) / Math.tan(THREE.MathUtils.degToRad(camera.fov / 2));
  camera.position.set(centre.x, centre.y, centre.z + distance);
  camera.lookAt(centre);
  camera.near = distance / 100;
  camera.far = distance * 100;
  key.position.set(centre.x + 0.3 * distance, centre.y + 0.5 * distance, centre.z + distance);
  let targets = 0;
  gltf.scene.traverse((o) => { if (o.isMesh && o.morphTargetInfluences) targets = o.morphTargetInfluences.length; });
  const extras = ((gltf.parser.json.nodes[0] || {}).extras || {}).articulate || {};
  if (gltf.animations.length) {
    mixer = new THREE.AnimationMixer(gltf.scene);
    mixer.clipAction(gltf.animations[0]).play();
    duration = gltf.animations[0].duration;
  }
  duration = Math.max(duration, extras.duration || 0);
  scrub.max = duration;
  resize();
  status.textContent = 'ready: ' + targets + ' morph targets, ' + duration.toFixed(2) + ' s';
  requestAnimationFrame(frame);
}, fail);
</script>
</body>
</html>
)";

/**
 * Where three.js is when no folder is given: $ARTICULATE_THREE_DIR; else
 * `share/articulate/three` of the prefix this library is installed in
 * (found from the library's own path, so that a moved prefix still works);
 * else the build's npm folder (a build tree has no share/ beside its lib/).
 */
std::string DefaultThreeDirectory()
{
  const char* environment = std::getenv("ARTICULATE_THREE_DIR");
  if (environment && *environment)
  {
    return environment;
  }
  Dl_info info;
  if (::dladdr(reinterpret_cast<void*>(&DefaultThreeDirectory), &info) && info.dli_fname)
  {
    const std::string library = info.dli_fname;
    const std::size_t slash = library.rfind('/');
    const std::string installed =
      (slash == std::string::npos ? std::string(".") : library.substr(0, slash)) + "/../" + ARTICULATE_INSTALLED_THREE_DIR;
    if (std::ifstream(installed + "/package.json").good())
    {
      return installed;
    }
  }
  return ARTICULATE_DEFAULT_THREE_DIR;
}

std::string Replace(std::string text, const std::string& key, const std::string& value)
{
  const std::size_t at = text.find(key);
  return at == std::string::npos ? text : text.replace(at, key.size(), value);
}
} // namespace

bool vtkAnimationPageWriter::Write()
{
  return articulate::RunReportingErrors(this, this->ErrorMessage, [this] {
    using namespace articulate;
    if (this->FileName.empty() || this->GLBFile.empty())
    {
      throw std::runtime_error("vtkAnimationPageWriter: no FileName or no GLBFile");
    }
    std::string three = this->ThreeDirectory;
    if (three.empty())
    {
      three = DefaultThreeDirectory();
    }
    ModuleBundle bundle(three);
    for (const auto& entry : EntryModules)
    {
      bundle.Add(entry.first, entry.second);
    }
    const std::string glb = ReadFileBytes(this->GLBFile);
    if (glb.size() < 12 || glb.compare(0, 4, "glTF") != 0)
    {
      throw std::runtime_error(this->GLBFile + ": not a binary glTF file");
    }
    std::string page = Replace(Replace(PageHead, "@TITLE@", EscapeHTML(this->Title)), "@IMPORTMAP@", bundle.ImportMap());
    if (!this->AudioFile.empty())
    {
      page += "<audio id=\"audio\" preload=\"auto\" src=\"data:" + AudioType(this->AudioFile) + ";base64," +
        Base64(ReadFileBytes(this->AudioFile)) + "\"></audio>\n";
    }
    page += "<script id=\"glb\" type=\"application/octet-stream\">" + Base64(glb) + "</script>\n";
    page += PageScript;
    WriteFileAtomically(this->FileName, page);
    this->Size = static_cast<long long>(page.size());
  }) != 0;
}

void vtkAnimationPageWriter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << this->FileName << "\n";
  os << indent << "GLBFile: " << this->GLBFile << "\n";
  os << indent << "AudioFile: " << this->AudioFile << "\n";
  os << indent << "Title: " << this->Title << "\n";
  os << indent << "ThreeDirectory: " << this->ThreeDirectory << "\n";
}
