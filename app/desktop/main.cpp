// telar: the desktop app. Everything lives in telar_desktop; see Application.h.
#include "Application.h"

int main(int argc, char** argv) {
    return telar::desktop::runApplication(argc, argv);
}
