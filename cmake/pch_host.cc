// The source of the precompiled-header hosts (cmake/alphred_pch.cmake): nothing of its own;
// the build compiles the shared precompiled header beside it.
