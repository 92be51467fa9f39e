/* Interrupt entries for the C++ bodies in board_isr_table (interrupts.hpp). The CPU
 * has stacked SR at 0(sp), PC at 2(sp) and the format/vector word (4 x the vector
 * number in its low 12 bits) at 6(sp). The table slot of vector n is at 8 n:
 * {body, context}. */

    .text

    /* Integer-only bodies: the registers a C++ function may clobber, the call, RTE. */
    .globl  board_isr_entry
board_isr_entry:
    movem.l %d0-%d1/%a0-%a1, -(%sp)
    move.w  22(%sp), %d0            /* format/vector word, above the 16 saved bytes */
    and.w   #0x0FFC, %d0
    lea     board_isr_table, %a0
    move.l  4(%a0,%d0.w*2), -(%sp)  /* context */
    move.l  0(%a0,%d0.w*2), %a0     /* body */
    jsr     (%a0)
    addq.l  #4, %sp
    movem.l (%sp)+, %d0-%d1/%a0-%a1
    rte

    /* Bodies that use the 68881 (the servo tick's conversions to units): its context
     * around the call (MC68881 UM 6.4). The state frame's size depends on what the 68881
     * was doing, so it is saved first and restored last; a null frame (version byte 0)
     * means it holds nothing of the interrupted code. Of the data registers only FP0-FP1,
     * as of the integer ones only d0-d1/a0-a1: the m68k ABI has a C++ body keep FP2-FP7
     * itself, and six registers fewer each way is about 300 clocks a tick. */
    .globl  board_isr_entry_fpu
board_isr_entry_fpu:
    movem.l %d0-%d1/%a0-%a1, -(%sp)
    move.w  22(%sp), %d0
    and.w   #0x0FFC, %d0
    lea     board_isr_table, %a1
    lea     0(%a1,%d0.w*2), %a1     /* the slot, kept in a1 across the FPU save */
    fsave   -(%sp)
    tst.b   (%sp)
    beq.s   1f
    fmovem.x %fp0-%fp1, -(%sp)
    fmovem.l %fpcr/%fpsr/%fpiar, -(%sp)
    move.l  #-1, -(%sp)             /* flag: the registers are on the stack */
    bra.s   2f
1:  clr.l   -(%sp)                  /* flag: null frame, no registers saved */
2:  moveq   #0, %d0                 /* the body's maths: round to nearest, no traps */
    fmove.l %d0, %fpcr              /* (from d0: the harness's emulator faults on #0) */
    move.l  4(%a1), -(%sp)
    move.l  (%a1), %a0
    jsr     (%a0)
    addq.l  #4, %sp
    tst.l   (%sp)+
    beq.s   3f
    fmovem.l (%sp)+, %fpcr/%fpsr/%fpiar
    fmovem.x (%sp)+, %fp0-%fp1
3:  frestore (%sp)+
    movem.l (%sp)+, %d0-%d1/%a0-%a1
    rte

    /* A vector the monitor kept, through the image's safe state first: interrupts
     * masked, board_enter_safe_state(), then the monitor's own handler for the same
     * vector, entered with every register and the CPU's frame as they were. */
    .globl  board_safe_state_then_monitor
board_safe_state_then_monitor:
    ori.w   #0x0700, %sr            /* no tick may drive an output again meanwhile */
    subq.l  #4, %sp                 /* room for the monitor handler's address */
    movem.l %d0-%d1/%a0-%a1, -(%sp)
    jsr     board_enter_safe_state
    move.w  26(%sp), %d0            /* format/vector word: 16 saved + 4 room + SR + PC */
    and.l   #0x0FFC, %d0
    move.l  __monitor_vbr, %a0
    move.l  0(%a0,%d0.l), 16(%sp)
    movem.l (%sp)+, %d0-%d1/%a0-%a1
    rts                             /* "returns" into the monitor's handler */
