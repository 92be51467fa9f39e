/* Start-up for an IV-3201A image: the RAM vector table at the image start and the
 * entry point the ROM monitor's 'G' jumps to. Everything that can be C++ is in
 * startup.cpp; this file holds only what needs the CPU directly. */

    .section .vectors,"aw"
    .globl  __vector_table
__vector_table:
    .long   __stack_top             /* 0: reset SSP (not used for a RAM image) */
    .long   _start                  /* 1: reset PC */
    .rept   254
    .long   __exception_entry       /* 2-255: the default handler until start-up says otherwise */
    .endr

    .data
    .globl  __monitor_vbr, __monitor_sp
    .align  4
__monitor_vbr:  .long 0             /* in .data, not .bss: written before .bss is cleared */
__monitor_sp:   .long 0

    .section .text.start,"ax"
    .globl  _start
_start:
    move.w  #0x2700, %sr            /* supervisor, interrupts masked until the image says */
    movec   %vbr, %d0
    move.l  %d0, __monitor_vbr
    move.l  %sp, __monitor_sp
    lea     __stack_top, %sp
    jsr     board_start
    /* fall through: board_start returns only when the image is done */

    .globl  board_return_to_monitor
board_return_to_monitor:
    move.w  #0x2700, %sr
    move.l  __monitor_vbr, %d0
    movec   %d0, %vbr
    move.l  __monitor_sp, %sp
    trap    #15
    .word   0x0063                  /* .RETURN (board_table.hpp: kMonitorReturn) */
1:  stop    #0x2700                 /* no monitor took us back: stay stopped, interrupts off */
    bra.s   1b

    .text
    .globl  board_set_vbr
board_set_vbr:                      /* void board_set_vbr(const void* table) */
    move.l  4(%sp), %d0
    movec   %d0, %vbr
    rts

    /* Every vector lands here until an image installs its own handler. The frame the
     * CPU stacked (SR, PC, format/vector word) tells board_unhandled_exception which
     * vector it was; it prints it and never returns. No FPU state is touched. */
    .globl  __exception_entry
__exception_entry:
    move.w  #0x2700, %sr
    movem.l %d0-%d7/%a0-%a6, -(%sp)
    pea     60(%sp)                 /* the CPU's exception frame, above the 15 saved registers */
    jsr     board_unhandled_exception
    bra     board_return_to_monitor

    /* 68881 presence: FNOP on a 68020 without a coprocessor takes the line-F vector.
     * board_fpu_present() installs this handler around the probe. */
    .globl  board_fpu_probe, board_line_f_during_probe
board_fpu_probe:                    /* bool board_fpu_probe(): true if FNOP executed */
    clr.b   board_fpu_missing
    fnop
    tst.b   board_fpu_missing
    seq     %d0
    and.l   #1, %d0
    rts

board_line_f_during_probe:
    move.b  #1, board_fpu_missing
    addq.l  #4, 2(%sp)              /* skip the 4-byte FNOP */
    rte

    .bss
board_fpu_missing: .space 2
