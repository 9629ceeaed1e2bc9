// Whether a file can be handed to dlopen without the process dying on it.
//
// The dynamic loader maps a library's segments as its program headers say;
// a file shorter than they claim (a copy cut short, a disk that filled up)
// is mapped anyway and the first access past its end raises SIGBUS. This
// check reads the headers and compares every extent they claim with the
// file's size.
#pragma once

#include <string>
#include <vector>

namespace gig {

// "" when the ELF file at `path` holds everything its headers claim;
// otherwise why not, e.g. "truncated: PT_LOAD segment 2 ends at byte 90112,
// the file has 4096 bytes".
std::string ElfImageProblem(const std::string& path);

// The DT_NEEDED names of the ELF file at `path` (libgig-mas.so, libc.so.6,
// ...), for a file ElfImageProblem accepted; empty if it has none or they
// cannot be read.
std::vector<std::string> ElfNeededLibraries(const std::string& path);

}  // namespace gig
