// A deliberate data race (two threads increment one plain int): under ThreadSanitizer this
// program must be reported and fail, which shows the threaded tests really run instrumented.
#include <cstdio>
#include <thread>

int main() {
  int counter = 0;
  auto work = [&counter] {
    for (int i = 0; i < 1000; ++i) ++counter;
  };
  std::thread a(work), b(work);
  a.join();
  b.join();
  std::printf("counter %d\n", counter);
  return 0;
}
