/* mps2-an500 (QEMU's Cortex-M7) with the embedded configuration's budget:
 * 128 KiB of flash and 256 KiB of RAM, 32 KiB of it reserved for the stack.
 * An image that does not fit fails to link. The layout is picolibc's. */
__flash = 0x00000000;
__flash_size = 128K;
__ram = 0x20000000;
__ram_size = 256K;
__stack_size = 32K;
INCLUDE picolibcpp.ld
