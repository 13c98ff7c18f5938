/* mps2-an500 with all of QEMU's memory (4 MiB flash, 4 MiB RAM): for images
 * outside the board budget, such as the paper's configuration. */
__flash = 0x00000000;
__flash_size = 4M;
__ram = 0x20000000;
__ram_size = 4M;
__stack_size = 64K;
INCLUDE picolibcpp.ld
