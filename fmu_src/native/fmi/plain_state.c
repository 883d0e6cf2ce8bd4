/* Plain fixed-size unit states (plain_state.h). */
#include "fmi/plain_state.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

void *plain_state_copy(const void *values, size_t size)
{
    void *copy = malloc(size);
    if (copy)
        memcpy(copy, values, size);
    return copy;
}

void *plain_state_deserialize(const unsigned char *bytes, size_t given, size_t size, const char *what,
                              char *message, size_t message_size)
{
    void *state;
    if (given != size) {
        snprintf(message, message_size, "%s state has %zu bytes, not %zu", what, size, given);
        return NULL;
    }
    if (!(state = plain_state_copy(bytes, size)))
        snprintf(message, message_size, "out of memory");
    return state;
}
