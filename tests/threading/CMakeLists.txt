# Concurrency of whole rigs through the C API (issue 16): separate graphs on separate threads, and
# objects of one graph read from many threads. Part of every suite; the `tsan` preset builds it
# alone under ThreadSanitizer (tools/test.sh tsan), where it must give 0 reports.
furrow_add_test(NAME furrow_threading_tests SOURCES concurrent_rigs_test.cpp DEPS Furrow::c Threads::Threads)
