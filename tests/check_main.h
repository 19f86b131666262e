/* check_main.h -- the main() shared by every unit-test program.
 *
 * Each tests/test_<concept>.c builds one Check suite in a function and ends
 * with IBV_TEST_MAIN(that_function). The program runs the suite, prints
 * Check's summary and exits non-zero if any test failed. Tests write files
 * only under the directory named by $IBV_TMP (default: build/tmp). */
#ifndef IBV_CHECK_MAIN_H
#define IBV_CHECK_MAIN_H
#include <check.h>
#include <stdlib.h>

#define IBV_TEST_MAIN(suite_fn)                       \
  int main(void) {                                    \
    SRunner *runner = srunner_create(suite_fn());     \
    srunner_run_all(runner, CK_NORMAL);               \
    int failed = srunner_ntests_failed(runner);       \
    srunner_free(runner);                             \
    return failed == 0 ? EXIT_SUCCESS : EXIT_FAILURE; \
  }

/* Directory for files a test writes. */
static inline const char *ibv_test_tmpdir(void) {
  const char *d = getenv("IBV_TMP");
  return d && *d ? d : "build/tmp";
}
#endif
