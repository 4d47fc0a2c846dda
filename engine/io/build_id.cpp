#include "io/build_id.hpp"

#include <elf.h>
#include <link.h>

#include <cstring>

namespace rsph::io {

namespace {

// The NT_GNU_BUILD_ID note among the program headers of the first object dl_iterate_phdr reports:
// the executable itself.
int find_build_id(dl_phdr_info* info, std::size_t, void* data) {
    auto& out = *static_cast<std::string*>(data);
    for (int i = 0; i < info->dlpi_phnum && out.empty(); ++i) {
        const ElfW(Phdr)& ph = info->dlpi_phdr[i];
        if (ph.p_type != PT_NOTE) continue;
        const char* p = reinterpret_cast<const char*>(info->dlpi_addr + ph.p_vaddr);
        const char* const end = p + ph.p_memsz;
        while (p + sizeof(ElfW(Nhdr)) <= end) {
            const auto* note = reinterpret_cast<const ElfW(Nhdr)*>(p);
            const char* name = p + sizeof(ElfW(Nhdr));
            const auto* desc = reinterpret_cast<const unsigned char*>(name + ((note->n_namesz + 3u) & ~3u));
            if (note->n_type == NT_GNU_BUILD_ID && note->n_namesz == 4 && std::memcmp(name, "GNU", 4) == 0) {
                static const char hex[] = "0123456789abcdef";
                for (unsigned k = 0; k < note->n_descsz; ++k) {
                    out += hex[desc[k] >> 4];
                    out += hex[desc[k] & 15];
                }
                break;
            }
            p = reinterpret_cast<const char*>(desc) + ((note->n_descsz + 3u) & ~3u);
        }
    }
    return 1;  // the executable only
}

}  // namespace

const std::string& build_id() {
    static const std::string id = [] {
        std::string out;
        dl_iterate_phdr(find_build_id, &out);
        return out.empty() ? std::string("unknown") : out;
    }();
    return id;
}

}  // namespace rsph::io
