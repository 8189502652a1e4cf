// tinyobjloader compiled here from Debian's header (libtinyobjloader-dev ships the whole
// implementation in tiny_obj_loader.h) instead of linked from its shared library: used in the
// sanitizer build, so that AddressSanitizer, UndefinedBehaviorSanitizer and libFuzzer's coverage
// see inside the OBJ parser the fuzz target drives (renderer/scene/CMakeLists.txt).
#define TINYOBJLOADER_IMPLEMENTATION
#include <tiny_obj_loader.h>
