// The window layout as ImGui's imgui.ini text, kept through the settings store (the page's
// localStorage on the web) under "imgui.ini", tagged with the display size it was saved at.
// Used on the web only; native runs keep the code's layout (reproducible screenshots).
#pragma once

#include <imgui.h>

#include <string>

namespace weecbs::platform {

// Call once, after the backends' NewFrame set DisplaySize and before ImGui::NewFrame:
// loads the saved layout if it was saved at this display size.
void restore_layout(ImVec2 display);
bool layout_restored();
// After a frame: writes the layout when ImGui marks it changed (every io.IniSavingRate s).
void save_layout_if_changed();
std::string layout_text();  // the current layout as saved (tests)

}  // namespace weecbs::platform
