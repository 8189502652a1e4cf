// tinygltf compiled here from Debian's header (libtinygltf-dev ships the whole implementation in
// tiny_gltf.h) instead of linked from its shared library: used in the sanitizer build, so that
// AddressSanitizer, UndefinedBehaviorSanitizer and libFuzzer's coverage see inside the glTF
// parser the fuzz target drives (renderer/scene/CMakeLists.txt). Its default image callbacks
// call stb_image and stb_image_write, whose implementations are Debian's libstb (as the shared
// library's are); the loader installs its own callback and never decodes an image through it.
#define TINYGLTF_IMPLEMENTATION
#include <tiny_gltf.h>
