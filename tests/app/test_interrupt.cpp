// The stop signals: a signal asks the run to stop; the same signal again within 250 ms is the same
// stop delivered twice (`timeout -s INT` signals the child and its process group), so the run
// still finishes its step, checkpoints and writes its status; a second stop later ends the
// process at once.
#include "app/run/interrupt.h"

#include <gtest/gtest.h>

#include <chrono>
#include <csignal>
#include <thread>

namespace {

TEST(Interrupt, TheSameStopDeliveredTwiceIsOneStop) {
  app::install_interrupt_handlers();
  app::reset_interrupt();
  ASSERT_EQ(app::interrupt_signal(), 0);
  std::raise(SIGINT);  // the handler has run when raise returns
  EXPECT_EQ(app::interrupt_signal(), SIGINT);
  std::raise(SIGINT);  // at once again: this process must live on
  EXPECT_EQ(app::interrupt_signal(), SIGINT);
  EXPECT_EQ(app::interrupted_exit_code(SIGINT), 130);
  app::reset_interrupt();
}

TEST(InterruptDeathTest, ASecondStopLaterEndsTheProcessAtOnce) {
  EXPECT_EXIT(
      {
        app::install_interrupt_handlers();
        app::reset_interrupt();
        std::raise(SIGTERM);
        std::this_thread::sleep_for(std::chrono::milliseconds(400));
        std::raise(SIGTERM);
        std::_Exit(0);  // not reached
      },
      testing::KilledBySignal(SIGTERM), "");
}

}  // namespace
