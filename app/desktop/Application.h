#pragma once

namespace telar::desktop {

/// The whole of telar's main(): parses the command line (before any display is needed, so
/// bad arguments exit 2 even without one), loads the plugins, then either opens the main
/// window, or grabs a capture (--grab) or measures rates (--measure) and quits.
int runApplication(int argc, char** argv);

} // namespace telar::desktop
