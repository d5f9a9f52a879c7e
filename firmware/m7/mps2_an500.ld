/* The child's firmware on QEMU's mps2-an500 (Cortex-M7): code and constants in ZBT SSRAM1
   at 0x00000000 (standing in for flash), data, heap and stack in ZBT SSRAM2/3 at
   0x20000000. A real board changes the two regions' origins and lengths (an STM32H743:
   FLASH 0x08000000 2M, RAM = DTCM 0x20000000 128K or AXI SRAM 0x24000000 512K). */
MEMORY
{
  FLASH (rx)  : ORIGIN = 0x00000000, LENGTH = 4M
  RAM   (rwx) : ORIGIN = 0x20000000, LENGTH = 4M
}

/* Start-up allocations (the detector's working memory, made once) come from the heap;
   the stack is painted at reset and measured at exit. */
HEAP_SIZE  = DEFINED(HEAP_SIZE)  ? HEAP_SIZE  : 512K;
STACK_SIZE = DEFINED(STACK_SIZE) ? STACK_SIZE : 32K;

ENTRY(Reset_Handler)

SECTIONS
{
  .text :
  {
    KEEP(*(.vectors))
    *(.text .text.*)
    *(.rodata .rodata.*)
    . = ALIGN(4);
    __preinit_array_start = .;
    KEEP(*(.preinit_array))
    __preinit_array_end = .;
    __init_array_start = .;
    KEEP(*(SORT(.init_array.*)))
    KEEP(*(.init_array))
    __init_array_end = .;
    __fini_array_start = .;
    KEEP(*(.fini_array))
    __fini_array_end = .;
    KEEP(*(.init))
    KEEP(*(.fini))
    . = ALIGN(4);
  } > FLASH

  /* Unwind tables: empty in the firmware (no exceptions), named for the unwinder anyway. */
  .ARM.exidx :
  {
    __exidx_start = .;
    *(.ARM.exidx* .gnu.linkonce.armexidx.*)
    __exidx_end = .;
  } > FLASH

  .data : ALIGN(8)
  {
    __data_start__ = .;
    *(.data .data.*)
    *(.got .got.*)
    . = ALIGN(8);
    __data_end__ = .;
  } > RAM AT > FLASH
  __data_load__ = LOADADDR(.data);

  .bss (NOLOAD) : ALIGN(8)
  {
    __bss_start__ = .;
    *(.bss .bss.*)
    *(COMMON)
    . = ALIGN(8);
    __bss_end__ = .;
  } > RAM

  .heap (NOLOAD) : ALIGN(8)
  {
    __heap_start__ = .;
    . += HEAP_SIZE;
    __heap_end__ = .;
  } > RAM

  .stack (NOLOAD) : ALIGN(8)
  {
    __stack_limit__ = .;
    . += STACK_SIZE;
    __stack_top__ = .;
  } > RAM
}
