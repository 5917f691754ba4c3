/* A stand-in for Windows' bcryptprimitives.dll for wine 8.0, which lacks ProcessPrng (Windows 10
 * and later have it; Rust's std takes its random numbers from it). It fills the buffer from
 * RtlGenRandom (advapi32's SystemFunction036). Test use only: it is never packed in the FMU. */
#include <windows.h>

BOOLEAN WINAPI SystemFunction036(PVOID buffer, ULONG length);

__declspec(dllexport) BOOL WINAPI ProcessPrng(PBYTE data, SIZE_T length) {
    while (length > 0) {
        ULONG chunk = length > 0x10000000 ? 0x10000000 : (ULONG)length;
        if (!SystemFunction036(data, chunk)) return FALSE;
        data += chunk;
        length -= chunk;
    }
    return TRUE;
}
