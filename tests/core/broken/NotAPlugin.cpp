// An ordinary shared library: no Qt plugin metadata at all.
extern "C" int telar_test_not_a_plugin(int x) {
    return x + 1;
}
