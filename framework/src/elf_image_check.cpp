// See elf_image_check.h.
#include "elf_image_check.h"

#include <elf.h>
#include <fcntl.h>
#include <link.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdint>
#include <cstring>
#include <vector>

namespace gig {

namespace {

// The native ELF types: a 64-bit gig loads 64-bit libraries only.
using Ehdr = ElfW(Ehdr);
using Phdr = ElfW(Phdr);
using Shdr = ElfW(Shdr);
constexpr unsigned char kNativeClass = sizeof(void*) == 8 ? ELFCLASS64 : ELFCLASS32;
constexpr unsigned char kNativeData =
    __BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__ ? ELFDATA2LSB : ELFDATA2MSB;

// offset + count * size without overflow; false when it does not fit in 64 bits.
bool End(std::uint64_t offset, std::uint64_t count, std::uint64_t size, std::uint64_t& end) {
  if (size != 0 && count > (UINT64_MAX - offset) / size) return false;
  end = offset + count * size;
  return true;
}

std::string Truncated(const std::string& what, std::uint64_t end, std::uint64_t file_size) {
  return "truncated: " + what + " ends at byte " + std::to_string(end) + ", the file has " +
         std::to_string(file_size) + " bytes";
}

// A file read at offsets with pread(2), closed when it goes. Not a stream:
// a stream's seeks each refill its buffer, and a run checks every plugin
// library it loads (about 0.1 ms each that way).
class ElfFile {
 public:
  explicit ElfFile(const std::string& path) : fd_(::open(path.c_str(), O_RDONLY | O_CLOEXEC)) {
    struct stat st {};
    if (fd_ >= 0 && ::fstat(fd_, &st) == 0 && st.st_size > 0) size_ = static_cast<std::uint64_t>(st.st_size);
  }
  ~ElfFile() {
    if (fd_ >= 0) ::close(fd_);
  }
  ElfFile(const ElfFile&) = delete;
  ElfFile& operator=(const ElfFile&) = delete;

  bool is_open() const { return fd_ >= 0; }
  std::uint64_t size() const { return size_; }
  // `bytes` bytes at `offset`; false on a short read.
  bool Read(std::uint64_t offset, char* out, std::size_t bytes) const {
    while (bytes > 0) {
      const ssize_t n = ::pread(fd_, out, bytes, static_cast<off_t>(offset));
      if (n < 0 && errno == EINTR) continue;
      if (n <= 0) return false;
      out += n;
      offset += static_cast<std::uint64_t>(n);
      bytes -= static_cast<std::size_t>(n);
    }
    return true;
  }

 private:
  int fd_;
  std::uint64_t size_ = 0;
};

// Reads `count` objects of type T at `offset`; false on a short read.
template <typename T>
bool ReadAt(const ElfFile& in, std::uint64_t offset, std::size_t count, std::vector<T>& out) {
  out.resize(count);
  return in.Read(offset, reinterpret_cast<char*>(out.data()), count * sizeof(T));
}

}  // namespace

std::string ElfImageProblem(const std::string& path) {
  const ElfFile in(path);
  if (!in.is_open()) return "cannot open the file";
  const std::uint64_t file_size = in.size();
  if (file_size == 0) return "the file is empty";

  std::vector<unsigned char> ident;
  if (!ReadAt(in, 0, std::min<std::uint64_t>(file_size, EI_NIDENT), ident) ||
      ident.size() < SELFMAG || std::memcmp(ident.data(), ELFMAG, SELFMAG) != 0)
    return "not an ELF file (no ELF magic number)";
  if (ident.size() < EI_NIDENT) return Truncated("the ELF identification", EI_NIDENT, file_size);
  if (ident[EI_CLASS] != kNativeClass)
    return std::string("an ELF file of class ") + std::to_string(ident[EI_CLASS]) +
           ", this gig loads " + (kNativeClass == ELFCLASS64 ? "64" : "32") + "-bit ELF only";
  if (ident[EI_DATA] != kNativeData) return "an ELF file of the other byte order";
  if (file_size < sizeof(Ehdr)) return Truncated("the ELF header", sizeof(Ehdr), file_size);

  std::vector<Ehdr> header;
  if (!ReadAt(in, 0, 1, header)) return "cannot read the ELF header";
  const Ehdr& eh = header[0];
  if (eh.e_type != ET_DYN) return "not a shared library (ELF type " + std::to_string(eh.e_type) + ")";

  // Program headers: the table, then every loaded segment's bytes in the file.
  if (eh.e_phnum == 0) return "no program headers";
  if (eh.e_phentsize != sizeof(Phdr))
    return "program header entries of " + std::to_string(eh.e_phentsize) + " bytes, expected " +
           std::to_string(sizeof(Phdr));
  std::uint64_t end = 0;
  if (!End(eh.e_phoff, eh.e_phnum, sizeof(Phdr), end) || end > file_size)
    return Truncated("the program header table", end, file_size);
  std::vector<Phdr> segments;
  if (!ReadAt(in, eh.e_phoff, eh.e_phnum, segments)) return "cannot read the program headers";
  for (std::size_t i = 0; i < segments.size(); ++i) {
    const Phdr& ph = segments[i];
    if (ph.p_type != PT_LOAD && ph.p_type != PT_DYNAMIC) continue;
    if (!End(ph.p_offset, 1, ph.p_filesz, end) || end > file_size)
      return Truncated(std::string(ph.p_type == PT_LOAD ? "PT_LOAD" : "PT_DYNAMIC") + " segment " +
                           std::to_string(i),
                       end, file_size);
  }

  // Section headers (not used by the loader, but a table past the end says
  // the file was cut short).
  if (eh.e_shoff != 0) {
    if (eh.e_shentsize != sizeof(Shdr))
      return "section header entries of " + std::to_string(eh.e_shentsize) + " bytes, expected " +
             std::to_string(sizeof(Shdr));
    // e_shnum 0 with a table: the count is in the first entry (extended numbering).
    const std::uint64_t count = eh.e_shnum == 0 ? 1 : eh.e_shnum;
    if (!End(eh.e_shoff, count, sizeof(Shdr), end) || end > file_size)
      return Truncated("the section header table", end, file_size);
    std::vector<Shdr> sections;
    if (!ReadAt(in, eh.e_shoff, count, sections)) return "cannot read the section headers";
    for (std::size_t i = 0; i < sections.size(); ++i) {
      const Shdr& sh = sections[i];
      if (sh.sh_type == SHT_NOBITS || sh.sh_type == SHT_NULL) continue;
      if (!End(sh.sh_offset, 1, sh.sh_size, end) || end > file_size)
        return Truncated("section " + std::to_string(i), end, file_size);
    }
  }
  return "";
}

std::vector<std::string> ElfNeededLibraries(const std::string& path) {
  std::vector<std::string> needed;
  const ElfFile in(path);
  if (!in.is_open()) return needed;
  const std::uint64_t file_size = in.size();
  std::vector<Ehdr> header;
  std::vector<Phdr> segments;
  if (!ReadAt(in, 0, 1, header) || !ReadAt(in, header[0].e_phoff, header[0].e_phnum, segments))
    return needed;
  // The string table is named by its address: find it in the loaded segments.
  auto file_offset = [&](std::uint64_t address, std::uint64_t& offset) {
    for (const Phdr& ph : segments)
      if (ph.p_type == PT_LOAD && address >= ph.p_vaddr && address - ph.p_vaddr < ph.p_filesz) {
        offset = ph.p_offset + (address - ph.p_vaddr);
        return true;
      }
    return false;
  };
  for (const Phdr& ph : segments) {
    if (ph.p_type != PT_DYNAMIC) continue;
    std::vector<ElfW(Dyn)> dynamic;
    if (!ReadAt(in, ph.p_offset, ph.p_filesz / sizeof(ElfW(Dyn)), dynamic)) return needed;
    std::uint64_t table = 0, table_size = 0;
    bool has_table = false;
    for (const auto& entry : dynamic) {
      if (entry.d_tag == DT_STRTAB) has_table = file_offset(entry.d_un.d_ptr, table);
      if (entry.d_tag == DT_STRSZ) table_size = entry.d_un.d_val;
    }
    if (!has_table || table_size == 0 || table + table_size > file_size) return needed;
    std::vector<char> strings;
    if (!ReadAt(in, table, table_size, strings)) return needed;
    for (const auto& entry : dynamic) {
      if (entry.d_tag != DT_NEEDED || entry.d_un.d_val >= table_size) continue;
      const char* name = strings.data() + entry.d_un.d_val;
      needed.emplace_back(name, strnlen(name, table_size - entry.d_un.d_val));
    }
  }
  return needed;
}

}  // namespace gig
