// A shared library without Gratin's entry point.
extern "C" int something_else() {
    return 42;
}
