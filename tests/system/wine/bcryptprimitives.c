/* A stand-in for Windows' bcryptprimitives.dll, which Wine 8 lacks: Rust's
 * standard library imports its ProcessPrng (for HashMap's random keys)
 * since Rust 1.78, so without it no Rust .exe starts under Wine 8. The
 * system tests build it with MinGW into their Wine prefix; lueur's own
 * builds never use it (Windows 10 and newer have the real one). */
#include <windows.h>
#include <ntsecapi.h>

BOOL WINAPI ProcessPrng(PBYTE data, SIZE_T len)
{
    while (len > 0) {
        ULONG n = len > 0x10000000 ? 0x10000000 : (ULONG)len;
        if (!RtlGenRandom(data, n))
            return FALSE;
        data += n;
        len -= n;
    }
    return TRUE;
}
