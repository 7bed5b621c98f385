add_library(stance_core STATIC geometry.cpp pull.cpp)
target_link_libraries(stance_core PUBLIC stance_warnings)
# SHA-256 (recordings, profile identity): OpenSSL's libcrypto, only for what links this.
find_package(OpenSSL REQUIRED COMPONENTS Crypto)
add_library(stance_sha256 STATIC sha256.cpp)
target_link_libraries(stance_sha256 PUBLIC stance_warnings PRIVATE OpenSSL::Crypto)
