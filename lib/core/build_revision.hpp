#pragma once
// The source revision this program was built from: `git describe --always --dirty` of the
// tree at build time ("unknown" outside a git checkout). Every run file records it, so a result
// names the code that computed it.
namespace sf {

const char *build_revision();

} // namespace sf
