# Modules in dependency order (DESIGN.md): core <- model <- ... <- runtime <- app.
add_subdirectory(core)
