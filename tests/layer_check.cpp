// Linked with one library's every object (CMake's WHOLE_ARCHIVE) and only the libraries it
// declares: the link fails when a layer calls into one above it (docs/architecture.md).
int main() { return 0; }
