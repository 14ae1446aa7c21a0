#pragma once
// Every test file keeps its code in a namespace of its own, HVSPH_UNITY_ID: the tests are compiled
// a few files to a translation unit (a unity build, tests/CMakeLists.txt), which names the
// namespace anew for each file, so that two files' helpers of one name do not meet. A file
// compiled on its own gets this name.
#ifndef HVSPH_UNITY_ID
#define HVSPH_UNITY_ID hvsph_test
#endif
