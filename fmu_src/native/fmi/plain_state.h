/* The state functions of unit.h for a unit whose state is one block of plain
 * values (numbers, no pointers), as the vehicle's and the driver's are: a
 * copy is a memcpy, and the serialised form is the block itself. */
#ifndef COMBINED_SLIP_PLAIN_STATE_H
#define COMBINED_SLIP_PLAIN_STATE_H

#include <stddef.h>

/* A copy of the ``size`` bytes at ``values`` (free it with free), or NULL when out of memory. */
void *plain_state_copy(const void *values, size_t size);
/* A state of ``size`` bytes read from ``given`` serialised bytes, or NULL with the reason in ``message``
 * (``what`` names the state there). */
void *plain_state_deserialize(const unsigned char *bytes, size_t given, size_t size, const char *what,
                              char *message, size_t message_size);

#endif
