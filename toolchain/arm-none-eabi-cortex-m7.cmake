# Bare-metal Cortex-M7 with the double-precision FPU (FPv5-D16), hard float,
# picolibc with semihosting. Runs under QEMU's mps2-an500.
#   cmake --preset m7
set(CMAKE_SYSTEM_NAME Generic)
set(CMAKE_SYSTEM_PROCESSOR arm)
set(CMAKE_TRY_COMPILE_TARGET_TYPE STATIC_LIBRARY)

set(CMAKE_C_COMPILER arm-none-eabi-gcc)
set(CMAKE_CXX_COMPILER arm-none-eabi-g++)
set(CMAKE_ASM_COMPILER arm-none-eabi-gcc)
set(CMAKE_AR arm-none-eabi-ar)
set(CMAKE_RANLIB arm-none-eabi-ranlib)
set(CMAKE_OBJCOPY arm-none-eabi-objcopy)
set(CMAKE_SIZE arm-none-eabi-size)
set(CMAKE_NM arm-none-eabi-nm)

# CMake links with the compile flags, so the specs are given once, here.
set(MPPI_VS_M7_FLAGS "-mcpu=cortex-m7 -mfpu=fpv5-d16 -mfloat-abi=hard -mthumb --specs=picolibcpp.specs --oslib=semihost --crt0=semihost")
set(CMAKE_C_FLAGS_INIT "${MPPI_VS_M7_FLAGS}")
set(CMAKE_CXX_FLAGS_INIT "${MPPI_VS_M7_FLAGS}")

# Each .elf runs under QEMU; ctest passes or fails on its exit code.
set(CMAKE_CROSSCOMPILING_EMULATOR
    timeout;120;qemu-system-arm;-M;mps2-an500;-nographic;-semihosting-config;enable=on,target=native;-icount;shift=0,align=off,sleep=off;-kernel)

set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
set(CMAKE_FIND_ROOT_PATH_MODE_LIBRARY ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_INCLUDE ONLY)
set(MPPI_VS_BOARD mps2_an500)
