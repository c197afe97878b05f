// SPDX-License-Identifier: MIT
#pragma once
// The viewer's message log: what the panels and the background jobs tell the user (the Messages section
// lists it, the toasts show its recent errors and warnings). A type of its own so that a panel can report
// without knowing the Viewer.
#include <cstddef>
#include <cstdio>
#include <deque>
#include <string>
#include <utility>

namespace relief::viewer {

enum class MessageLevel { Info, Warning, Error };

struct Message {
    MessageLevel level;
    std::string text;
    double time_seconds;  ///< the viewer's clock when it was added (toasts fade by it)
};

class MessageLog {
public:
    static constexpr std::size_t kCapacity = 50;  ///< the oldest messages go beyond this

    /// Adds a message stamped with the clock; warnings and errors also go to stderr ("relief view: ...").
    void add(MessageLevel level, std::string text) {
        if (level != MessageLevel::Info) std::fprintf(stderr, "relief view: %s\n", text.c_str());
        messages_.push_back({level, std::move(text), clock_seconds_});
        while (messages_.size() > kCapacity) messages_.pop_front();
    }
    /// The viewer's clock (seconds), set each frame: the time stamp of what is added from then on.
    void set_clock(double seconds) { clock_seconds_ = seconds; }

    std::deque<Message>::const_iterator begin() const { return messages_.begin(); }
    std::deque<Message>::const_iterator end() const { return messages_.end(); }
    std::deque<Message>::const_reverse_iterator rbegin() const { return messages_.rbegin(); }
    std::deque<Message>::const_reverse_iterator rend() const { return messages_.rend(); }
    std::size_t size() const { return messages_.size(); }

private:
    std::deque<Message> messages_;
    double clock_seconds_ = 0.0;
};

}  // namespace relief::viewer
