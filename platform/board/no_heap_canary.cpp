// Must fail to link under the no-heap flags (board.no_heap_link_fails_on_malloc).
#include <cstdlib>

int main() {
  void* p = std::malloc(16);
  std::free(p);
  return p != nullptr;
}
