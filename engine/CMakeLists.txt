# engine/: rendering and media (DESIGN.md). EGL + OpenGL 4.5 core, assimp import,
# stb for reading images, libspng for writing PNG. Reads and writes media only.
file(GLOB_RECURSE INTENT_ENGINE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
pkg_check_modules(ASSIMP REQUIRED IMPORTED_TARGET assimp)
pkg_check_modules(SPNG REQUIRED IMPORTED_TARGET spng)
# libdeflate (Debian libdeflate-dev) compresses the fast PNGs of rendered frames.
pkg_check_modules(DEFLATE REQUIRED IMPORTED_TARGET libdeflate)
pkg_check_modules(EGL REQUIRED IMPORTED_TARGET egl)
pkg_check_modules(OPENGL REQUIRED IMPORTED_TARGET opengl)
find_package(Threads REQUIRED)
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)
# glTF export writes through tinygltf (Debian libtinygltf-dev, a shared library).
pkg_check_modules(TINYGLTF REQUIRED IMPORTED_TARGET tinygltf)

add_library(intent_engine STATIC ${INTENT_ENGINE_SOURCES})
target_link_libraries(intent_engine PUBLIC Eigen3::Eigen PkgConfig::ASSIMP PkgConfig::SPNG PkgConfig::DEFLATE
                      PkgConfig::EGL PkgConfig::OPENGL PkgConfig::STB PkgConfig::TINYGLTF
                      Threads::Threads)
target_compile_definitions(intent_engine PUBLIC GL_GLEXT_PROTOTYPES)
