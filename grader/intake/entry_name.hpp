#pragma once
// An archive entry's name as the bytes of a file name the grader writes and shows: UTF-8 whatever
// the archive held. Zips mark UTF-8 names (general purpose bit 11) and libarchive hands those over
// as they are (archive.cpp); a name without the mark is whatever the packing machine used, and on
// the Russian Windows this course's students use, its "compressed folder" writes CP866.

#include <string>
#include <string_view>

namespace grader {

// `raw` when it is well-formed UTF-8; else `raw` read as CP866 when that gives letters (Cyrillic
// and ASCII, not CP866's box-drawing characters, which no name holds: such a name is in some other
// code page); else `raw` with every byte past ASCII written as %XX. In all three, a character that
// would disrupt a file name, a CSV row or a page (a control character, a bidirectional override) is
// written as %XX too.
std::string entry_name(std::string_view raw);

} // namespace grader
