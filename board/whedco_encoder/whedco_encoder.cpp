// Compiles the encoder driver for the board's bus, so the m68k build checks it.
#include "board/common/mmio_bus.hpp"
#include "board/whedco_encoder/encoder_card.hpp"

namespace mitpar::board::whedco {

template class WhedcoEncoderCard<MmioBus>;

}  // namespace mitpar::board::whedco
