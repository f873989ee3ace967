/*
 * cycle_bench.cpp - the firmware library's cycle bench for the ATmega328p at 16 MHz, run under simavr.
 *
 * Timer1 counts CPU cycles (prescaler 1) and its overflow interrupt extends it to 32 bits. For every estimator it prints
 *   cycles <name> <cycles per update, averaged over BENCH_TIMED updates>
 *   quat <name> <w> <x> <y> <z>     (the quaternion after the bench_inputs.h sequence, as IEEE-754 bits in hex)
 * on the UART, then "done", and sleeps with interrupts off, which ends the simulation.
 */
#include <avr/interrupt.h>
#include <avr/io.h>
#include <avr/sleep.h>

#include "tests/firmware/bench_entries.h"

#include <string.h>

static volatile uint16_t overflows;
static volatile float sink;
ISR(TIMER1_OVF_vect) { ++overflows; }

static uint32_t cycles() {
    const uint8_t sreg = SREG;
    cli();
    uint16_t lo = TCNT1;
    uint16_t hi = overflows;
    if ((TIFR1 & _BV(TOV1)) && lo < 0x8000u) ++hi; /* an overflow not yet serviced */
    SREG = sreg;
    return ((uint32_t)hi << 16) | lo;
}

static void putc_(char c) {
    while (!(UCSR0A & _BV(UDRE0))) {
    }
    UDR0 = (uint8_t)c;
}
static void puts_(const char *s) {
    while (*s) putc_(*s++);
}
static void putu(uint32_t v) {
    char buf[11];
    int8_t n = 0;
    do {
        buf[n++] = (char)('0' + v % 10);
        v /= 10;
    } while (v);
    while (n) putc_(buf[--n]);
}
static void puthex(float f) {
    uint32_t u;
    memcpy(&u, &f, sizeof(u));
    for (int8_t s = 28; s >= 0; s -= 4) putc_("0123456789abcdef"[(u >> s) & 0xF]);
}

int main() {
    UBRR0H = 0;
    UBRR0L = 8; /* 115200 baud at 16 MHz */
    UCSR0B = _BV(TXEN0);
    UCSR0C = _BV(UCSZ01) | _BV(UCSZ00);
    TCCR1A = 0;
    TCCR1B = _BV(CS10); /* prescaler 1: one count per CPU cycle */
    TIMSK1 = _BV(TOIE1);
    sei();

    const uint8_t n = benchEntryCount;
    for (uint8_t k = 0; k < n; ++k) {
        const BenchEntry &e = benchEntries[k];
        e.init();
        ImuVector g, a;
        /* The timed part: BENCH_STEPS updates; the input generation is timed alone below and subtracted. */
        uint32_t t0 = cycles();
        for (int32_t i = 0; i < BENCH_STEPS; ++i) {
            benchInput(i, &g, &a);
            e.update(g, a);
        }
        uint32_t total = cycles() - t0;
        /* The same loop around an empty update, to subtract. */
        t0 = cycles();
        for (int32_t i = 0; i < BENCH_STEPS; ++i) {
            benchInput(i, &g, &a);
            sink = g.x + a.z; /* something the compiler cannot drop */
        }
        const uint32_t overhead = cycles() - t0;
        const ImuQuaternion q = e.quat();
        puts_("cycles ");
        puts_(e.name);
        putc_(' ');
        putu((total - overhead) / BENCH_STEPS);
        putc_('\n');
        puts_("quat ");
        puts_(e.name);
        putc_(' ');
        puthex(q.w);
        putc_(' ');
        puthex(q.x);
        putc_(' ');
        puthex(q.y);
        putc_(' ');
        puthex(q.z);
        putc_('\n');
    }
    puts_("done\n");
    while (!(UCSR0A & _BV(TXC0)) && !(UCSR0A & _BV(UDRE0))) {
    }
    cli();
    set_sleep_mode(SLEEP_MODE_PWR_DOWN);
    sleep_enable();
    sleep_cpu();
    return 0;
}
