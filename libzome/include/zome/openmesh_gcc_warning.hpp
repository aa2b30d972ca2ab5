#pragma once
// GCC 12 reports a false "may be used uninitialized" inside OpenMesh's property vectors
// (PropertyT<T>::push_back inlined where a TriMesh is built, copied or given a property). It is
// reported at the standard library's allocator, so it must be off before the first standard
// header of the file: a file that meets it includes this header first, before every other
// include. Other compilers are not touched.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif
