// SPDX-License-Identifier: GPL-3.0-or-later
#include "dualcrane/drivers/modbus_server.hpp"

#include <algorithm>
#include <boost/asio/ip/tcp.hpp>
#include <boost/asio/post.hpp>
#include <boost/asio/read.hpp>
#include <boost/asio/serial_port.hpp>
#include <boost/asio/steady_timer.hpp>
#include <boost/asio/write.hpp>
#include <cstdio>
#include <limits>
#include <list>
#include <map>
#include <mutex>
#include <set>

#include "dualcrane/drivers/simulated_drive.hpp"
#include "serial_setup.hpp"

namespace dualcrane::drivers {
namespace {

namespace asio = boost::asio;
using tcp = asio::ip::tcp;
using boost::system::error_code;

struct Outcome {
  bool reply = true;  // false: the link is dropped, say nothing
  bool drop = false;  // close the connection
  modbus::Bytes pdu;
  double delay_s = 0;
};

// Whether the connection asking may write to `unit` (single master); empty: anyone may.
using MayWrite = std::function<bool(std::uint8_t unit)>;

// The drive-side meaning of one request PDU for one unit.
Outcome serve(const UnitMap& units, std::uint8_t unit, std::span<const std::uint8_t> pdu, double t,
              ServerStats& stats, std::mutex& mu, const MayWrite& may_write = {}) {
  Outcome o;
  {
    std::lock_guard lk(mu);
    ++stats.requests;
  }
  const auto it = units.find(unit);
  const std::uint8_t fc = pdu.empty() ? 0 : pdu[0];
  const auto exception = [&](modbus::Exception e) {
    std::lock_guard lk(mu);
    ++stats.exceptions;
    o.pdu = modbus::encode_exception(fc, e);
  };
  if (it == units.end()) {
    exception(modbus::Exception::GatewayTargetFailedToRespond);
    return o;
  }
  DriveModel& m = *it->second;
  if (m.link_dropped(t)) {
    std::lock_guard lk(mu);
    ++stats.dropped;
    o.reply = false;
    o.drop = true;
    return o;
  }
  o.delay_s = m.reply_delay_s(t);
  if (fc != 0x03 && fc != 0x04 && fc != 0x06 && fc != 0x10) {
    exception(modbus::Exception::IllegalFunction);
    return o;
  }
  modbus::Request req;
  try {
    req = modbus::decode_request(pdu);
  } catch (const modbus::RangeError& e) {
    exception(e.code);  // 03 for the quantity, 02 for a block past register 65535
    return o;
  } catch (const modbus::FrameError&) {
    exception(modbus::Exception::IllegalDataValue);
    return o;
  }
  std::uint8_t code = 0;
  std::vector<std::uint16_t> values;
  if (req.function == modbus::Function::ReadHoldingRegisters ||
      req.function == modbus::Function::ReadInputRegisters) {
    // Input registers mirror the holding registers: some masters poll status with FC04.
    code = m.read_registers(t, req.address, req.count, values);
  } else {
    if (may_write && !may_write(unit)) {
      {
        std::lock_guard lk(mu);
        ++stats.busy;
      }
      exception(modbus::Exception::ServerDeviceBusy);
      return o;
    }
    code = m.write_registers(t, req.address, req.values);
  }
  if (code != 0) {
    exception(static_cast<modbus::Exception>(code));
    return o;
  }
  o.pdu = modbus::encode_response(req, values);
  return o;
}

double default_clock() {
  return sim_clock_now();
}

}  // namespace

// ---- TCP --------------------------------------------------------------------------------

namespace {

constexpr double kNever = std::numeric_limits<double>::infinity();

// Seconds of the server's clock as a timer wait (at least 1 ms, so that a clock running slower
// than the steady clock re-checks at a bounded rate instead of spinning).
std::chrono::nanoseconds wait_for(double seconds) {
  const double s = std::clamp(seconds, 1e-3, 86'400.0);
  return std::chrono::nanoseconds(static_cast<long long>(s * 1e9));
}

double seconds(std::chrono::milliseconds ms) {
  return static_cast<double>(ms.count()) * 1e-3;
}

// Accept and serial-read retries: 100 ms doubling to 1 s, back to 100 ms after a success.
std::chrono::milliseconds next_backoff(std::chrono::milliseconds b) {
  using std::chrono::milliseconds;
  return b.count() == 0 ? milliseconds(100) : std::min(b * 2, milliseconds(1000));
}

std::string seconds_text(double s) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g s", s);
  return buf;
}

}  // namespace

struct ModbusTcpServer::Impl : std::enable_shared_from_this<ModbusTcpServer::Impl> {
  struct Session : std::enable_shared_from_this<Session> {
    // What the connection is waiting for, which decides the timeout that applies.
    enum class Phase {
      Idle,   // for a request: idle timeout from the connection or the last reply
      Frame,  // for the rest of a begun frame: frame timeout from its first bytes
      Delay,  // for the simulated reply delay: the server's own choice, no timeout
      Write,  // for the peer to take the reply: idle timeout from the start of the write
    };
    std::shared_ptr<Impl> server;
    tcp::socket socket;
    asio::steady_timer delay;
    asio::steady_timer watchdog;
    std::array<std::uint8_t, 512> chunk{};
    modbus::Bytes rx;  // received and not yet served: at most one partial frame after a read
    modbus::Bytes body;
    std::string peer;                     // "127.0.0.1:40312", for the log
    std::set<std::uint8_t> refusal_told;  // units whose refused write was already reported
    Phase phase = Phase::Idle;
    double since = 0;           // server clock when the current phase began
    double armed_for = kNever;  // server clock deadline the watchdog waits for
    bool stopped = false;
    Session(std::shared_ptr<Impl> s, tcp::socket sock)
        : server(std::move(s)),
          socket(std::move(sock)),
          delay(socket.get_executor()),
          watchdog(socket.get_executor()) {
      error_code ec;
      const auto ep = socket.remote_endpoint(ec);
      peer =
          ec ? std::string("a client") : ep.address().to_string() + ":" + std::to_string(ep.port());
    }
    ~Session() { server->release(this); }

    void start() {
      enter(Phase::Idle);
      read();
    }

    void enter(Phase p) {
      phase = p;
      since = server->clock();
      arm();
    }

    double deadline() const {
      const auto& o = server->options;
      const double idle = o.idle_timeout.count() > 0 ? seconds(o.idle_timeout) : kNever;
      const double frame = o.frame_timeout.count() > 0 ? seconds(o.frame_timeout) : kNever;
      switch (phase) {
        case Phase::Idle:
        case Phase::Write:
          return since + idle;
        case Phase::Frame:
          return since + std::min(frame, idle);
        case Phase::Delay:
          break;
      }
      return kNever;
    }

    // The watchdog stays armed for the earliest deadline seen; when it fires it re-checks
    // the current phase, so later deadlines need no re-arming (one timer operation per idle
    // period, not per request).
    void arm() {
      const double d = deadline();
      if (d >= armed_for || stopped) return;
      armed_for = d;
      watchdog.expires_after(wait_for(d - server->clock()));
      watchdog.async_wait([self = shared_from_this()](const error_code& ec) {
        if (ec == asio::error::operation_aborted) return;  // re-armed earlier, or stopped
        self->armed_for = kNever;
        if (self->stopped) return;
        const double now = self->server->clock();
        if (now >= self->deadline()) return self->time_out(now);
        self->arm();
      });
    }

    void time_out(double now) {
      {
        std::lock_guard lk(server->mu);
        ++server->stats.timed_out;
      }
      server->say(peer +
                  (phase == Phase::Frame ? " closed: a frame begun " + seconds_text(now - since) +
                                               " ago is not complete"
                   : phase == Phase::Write
                       ? " closed: it has not taken its reply for " + seconds_text(now - since)
                       : " closed: no request for " + seconds_text(now - since)));
      stop();
    }

    void read() {
      auto self = shared_from_this();
      socket.async_read_some(asio::buffer(chunk), [self](const error_code& ec, std::size_t n) {
        if (ec || self->stopped) return self->stop();
        self->rx.insert(self->rx.end(), self->chunk.begin(),
                        self->chunk.begin() + static_cast<std::ptrdiff_t>(n));
        self->next();
      });
    }

    // Serves the first complete frame in `rx`, or reads on. Requests are answered one at a
    // time in order, so a client that pipelines gets its replies in order.
    void next() {
      if (rx.size() >= modbus::kMbapSize) {
        modbus::MbapHeader h;
        try {
          h = modbus::parse_mbap(rx);
        } catch (const modbus::FrameError&) {
          return stop();  // not Modbus: hang up, as the spec allows
        }
        const std::size_t size = 6u + h.length;
        if (rx.size() >= size) {
          body.assign(rx.begin() + modbus::kMbapSize,
                      rx.begin() + static_cast<std::ptrdiff_t>(size));
          rx.erase(rx.begin(), rx.begin() + static_cast<std::ptrdiff_t>(size));
          return handle(h);
        }
      }
      if (rx.empty()) {
        if (phase != Phase::Idle) enter(Phase::Idle);
      } else if (phase != Phase::Frame) {
        enter(Phase::Frame);
      }
      read();
    }

    void handle(const modbus::MbapHeader& h) {
      enter(Phase::Delay);
      const double t = since;
      MayWrite may_write;
      if (server->options.single_master) {
        may_write = [this](std::uint8_t unit) { return server->claim(this, unit); };
      }
      Outcome o = serve(server->units, h.unit, body, t, server->stats, server->mu, may_write);
      if (o.drop) {
        // This unit's link "breaks": the connection dies. When every unit is gone the whole
        // simulator is off the network, and connecting is refused as with a pulled cable.
        stop();
        if (server->all_dropped()) server->close();
        return;
      }
      auto frame = std::make_shared<modbus::Bytes>(modbus::tcp_frame(h.transaction, h.unit, o.pdu));
      auto self = shared_from_this();
      auto send = [self, frame] {
        self->enter(Phase::Write);
        asio::async_write(self->socket, asio::buffer(*frame),
                          [self, frame](const error_code& ec, std::size_t) {
                            if (ec || self->stopped) return self->stop();
                            self->next();
                          });
      };
      if (o.delay_s <= 0) return send();
      delay.expires_after(std::chrono::nanoseconds(static_cast<long long>(o.delay_s * 1e9)));
      delay.async_wait([send](const error_code& ec) {
        if (!ec) send();
      });
    }

    void stop() {
      if (stopped) return;
      stopped = true;
      error_code ignored;
      socket.shutdown(tcp::socket::shutdown_both, ignored);
      socket.close(ignored);
      delay.cancel();
      watchdog.cancel();
      server->release(this);
      --server->open;
    }
  };

  asio::io_context& io;
  tcp::acceptor acceptor;
  asio::steady_timer retry;  // the next accept after a failed one
  UnitMap units;
  ClockFn clock;
  TcpServerOptions options;
  std::mutex mu;
  ServerStats stats;
  bool closed = false;
  std::list<std::weak_ptr<Session>> sessions;
  std::size_t open = 0;                  // sessions not stopped (io thread only)
  std::chrono::milliseconds backoff{0};  // 0 while accepting works
  std::uint64_t failed_accepts = 0;      // in the current run of failures, for the log
  bool refusing = false;                 // the cap's refusal was reported since the last admit
  // Single master: the connection that owns each unit's writes (io thread only).
  std::map<std::uint8_t, const Session*> owners;

  Impl(asio::io_context& ctx, const tcp::endpoint& ep, UnitMap u, ClockFn c, TcpServerOptions o)
      : io(ctx),
        acceptor(ctx),
        retry(ctx),
        units(std::move(u)),
        clock(c ? std::move(c) : ClockFn(default_clock)),
        options(std::move(o)) {
    acceptor.open(ep.protocol());
    acceptor.set_option(tcp::acceptor::reuse_address(true));
    acceptor.bind(ep);
    acceptor.listen();
  }

  // Only close() ends this loop: a failed accept (EMFILE when the descriptors are used up,
  // ENOBUFS...) is retried after a backoff, since the condition usually passes when some
  // connection closes. Retrying at once would spin: the pending connection stays readable.
  void accept() {
    auto self = shared_from_this();
    acceptor.async_accept([self](const error_code& ec, tcp::socket sock) {
      if (self->closed) return;
      if (ec == asio::error::connection_aborted) return self->accept();  // the client gave up
      if (ec) return self->accept_failed(ec);
      if (self->backoff.count() != 0) {
        self->say("accepting connections again after " + std::to_string(self->failed_accepts) +
                  " failed accepts");
        self->backoff = std::chrono::milliseconds(0);
        self->failed_accepts = 0;
      }
      self->admit(std::move(sock));
      self->accept();
    });
  }

  void accept_failed(const error_code& ec) {
    {
      std::lock_guard lk(mu);
      ++stats.accept_errors;
    }
    if (backoff.count() == 0) {
      say("accepting a connection failed (" + ec.message() +
          "); retrying every 100 ms to 1 s until it works");
    }
    ++failed_accepts;
    backoff = next_backoff(backoff);
    retry.expires_after(backoff);
    retry.async_wait([self = shared_from_this()](const error_code& e) {
      if (e || self->closed) return;
      self->accept();
    });
  }

  void admit(tcp::socket sock) {
    error_code ignored;
    if (all_dropped()) {
      sock.close(ignored);
      return;
    }
    if (options.max_connections != 0 && open >= options.max_connections) {
      {
        std::lock_guard lk(mu);
        ++stats.refused;
      }
      if (!refusing) {
        say("refusing connections: " + std::to_string(open) +
            " open, the maximum (each new one is closed at once until one closes)");
        refusing = true;
      }
      sock.close(ignored);
      return;
    }
    refusing = false;
    sock.set_option(tcp::no_delay(true), ignored);
    {
      std::lock_guard lk(mu);
      ++stats.connections;
    }
    auto s = std::make_shared<Session>(shared_from_this(), std::move(sock));
    sessions.remove_if([](const std::weak_ptr<Session>& w) { return w.expired(); });
    sessions.push_back(s);
    ++open;
    s->start();
  }

  void say(const std::string& text) const {
    if (options.log) options.log(text);
  }

  // Single master: true when `s` owns `unit` or takes it now (nobody does).
  bool claim(Session* s, std::uint8_t unit) {
    const auto it = owners.find(unit);
    if (it == owners.end()) {
      owners.emplace(unit, s);
      say("unit " + std::to_string(unit) + ": writes owned by " + s->peer);
      return true;
    }
    if (it->second == s) return true;
    if (s->refusal_told.insert(unit).second) {
      say("unit " + std::to_string(unit) + ": write from " + s->peer +
          " refused (exception 06 SERVER DEVICE BUSY): owned by " + it->second->peer);
    }
    return false;
  }

  void release(const Session* s) {
    for (auto it = owners.begin(); it != owners.end();) {
      if (it->second != s) {
        ++it;
        continue;
      }
      say("unit " + std::to_string(it->first) + ": " + s->peer +
          " closed; writes open to the next master");
      it = owners.erase(it);
    }
  }

  bool all_dropped() {
    const double t = clock();
    for (const auto& [unit, m] : units) {
      if (!m->link_dropped(t)) return false;
    }
    return !units.empty();
  }

  void close() {
    closed = true;
    error_code ignored;
    acceptor.close(ignored);
    retry.cancel();
    for (auto& w : sessions) {
      if (auto s = w.lock()) s->stop();
    }
    sessions.clear();
  }
};

ModbusTcpServer::ModbusTcpServer(asio::io_context& io, const std::string& host, std::uint16_t port,
                                 UnitMap units, ClockFn clock, TcpServerOptions options) {
  const tcp::endpoint ep(asio::ip::make_address(host), port);
  impl_ = std::make_shared<Impl>(io, ep, std::move(units), std::move(clock), std::move(options));
  impl_->accept();
}

ModbusTcpServer::~ModbusTcpServer() {
  // The io_context may already be stopped; closing from here is still safe for sockets.
  if (impl_) {
    auto impl = impl_;
    asio::post(impl->io, [impl] { impl->close(); });
  }
}

std::uint16_t ModbusTcpServer::port() const {
  return impl_->acceptor.local_endpoint().port();
}

void ModbusTcpServer::close() {
  auto impl = impl_;
  asio::post(impl->io, [impl] { impl->close(); });
}

ServerStats ModbusTcpServer::stats() const {
  std::lock_guard lk(impl_->mu);
  return impl_->stats;
}

// ---- RTU --------------------------------------------------------------------------------

struct ModbusRtuServer::Impl : std::enable_shared_from_this<ModbusRtuServer::Impl> {
  asio::io_context& io;
  asio::serial_port port;
  asio::steady_timer silence;
  asio::steady_timer reply_timer;
  asio::steady_timer retry;  // the next reopen after a failed read
  std::string device;
  modbus::SerialFormat format;
  UnitMap units;
  ClockFn clock;
  std::function<void(const std::string&)> log;
  std::mutex mu;
  ServerStats stats;
  std::array<std::uint8_t, 256> buf{};
  modbus::Bytes rx;
  bool closed = false;
  std::chrono::milliseconds backoff{0};  // 0 while the device reads
  std::uint64_t failed_reads = 0;        // in the current run of failures, for the log

  Impl(asio::io_context& ctx, const std::string& dev, const modbus::SerialFormat& f, UnitMap u,
       ClockFn c, std::function<void(const std::string&)> l)
      : io(ctx),
        port(ctx),
        silence(ctx),
        reply_timer(ctx),
        retry(ctx),
        device(dev),
        format(f),
        units(std::move(u)),
        clock(c ? std::move(c) : ClockFn(default_clock)),
        log(std::move(l)) {
    detail::open_serial(port, device, format);
  }

  void say(const std::string& text) const {
    if (log) log(text);
  }

  void read() {
    auto self = shared_from_this();
    port.async_read_some(asio::buffer(buf), [self](const error_code& ec, std::size_t n) {
      if (self->closed) return;
      if (ec) return self->read_failed(ec.message());
      if (self->backoff.count() != 0) {
        self->say("serial device " + self->device + " reads again after " +
                  std::to_string(self->failed_reads) + " failed reads or reopens");
        self->backoff = std::chrono::milliseconds(0);
        self->failed_reads = 0;
      }
      self->rx.insert(self->rx.end(), self->buf.begin(),
                      self->buf.begin() + static_cast<std::ptrdiff_t>(n));
      self->frames();
      self->read();
    });
  }

  // A read error on a serial line (EIO after a hang-up, EOF when a pty's other side closed, a
  // USB adapter unplugged) leaves the descriptor dead: reading it again fails again. So the
  // device is closed and reopened by name after a backoff, until it reads again; reported once
  // per outage, not once per retry.
  void read_failed(const std::string& why) {
    {
      std::lock_guard lk(mu);
      ++stats.read_errors;
    }
    if (backoff.count() == 0) {
      say("serial device " + device + ": " + why +
          "; reopening it every 100 ms to 1 s until it reads again");
    }
    ++failed_reads;
    error_code ignored;
    silence.cancel();
    reply_timer.cancel();
    port.close(ignored);
    rx.clear();  // a frame cut by the outage is no request
    backoff = next_backoff(backoff);
    retry.expires_after(backoff);
    retry.async_wait([self = shared_from_this()](const error_code& ec) {
      if (ec || self->closed) return;
      self->reopen();
    });
  }

  void reopen() {
    try {
      detail::open_serial(port, device, format);
    } catch (const std::exception& e) {
      return read_failed(e.what());
    }
    read();
  }

  void frames() {
    for (;;) {
      const auto want = modbus::rtu_expected_length(rx, true);
      if (want && rx.size() >= *want) {
        modbus::Bytes frame(rx.begin(), rx.begin() + static_cast<std::ptrdiff_t>(*want));
        rx.erase(rx.begin(), rx.begin() + static_cast<std::ptrdiff_t>(*want));
        handle(frame);
        continue;
      }
      break;
    }
    if (rx.empty()) return;
    // A frame whose length we cannot tell (unknown function, noise) ends at the silence.
    auto self = shared_from_this();
    silence.expires_after(modbus::rtu_frame_silence(format));
    silence.async_wait([self](const error_code& ec) {
      if (ec || self->closed || self->rx.empty()) return;
      auto frame = std::move(self->rx);
      self->rx.clear();
      self->handle(frame);
    });
  }

  void handle(const modbus::Bytes& frame) {
    modbus::RtuAdu adu;
    try {
      adu = modbus::parse_rtu(frame);
    } catch (const modbus::FrameError&) {
      rx.clear();  // a corrupted frame gets no answer; the master times out (spec 2.4.1)
      return;
    }
    const bool broadcast = adu.unit == 0;
    if (!broadcast && !units.count(adu.unit)) return;  // another slave's frame
    const double t = clock();
    if (broadcast) {
      for (const auto& [unit, m] : units) serve(units, unit, adu.pdu, t, stats, mu);
      return;
    }
    Outcome o = serve(units, adu.unit, adu.pdu, t, stats, mu);
    if (!o.reply) return;
    auto out = std::make_shared<modbus::Bytes>(modbus::rtu_frame(adu.unit, o.pdu));
    auto self = shared_from_this();
    auto send = [self, out] {
      if (!self->port.is_open()) return;  // the device went away meanwhile
      asio::async_write(self->port, asio::buffer(*out), [out](const error_code&, std::size_t) {});
    };
    // The master expects silence before our answer as before any frame.
    const auto wait = modbus::rtu_frame_silence(format) +
                      std::chrono::nanoseconds(static_cast<long long>(o.delay_s * 1e9));
    reply_timer.expires_after(wait);
    reply_timer.async_wait([send](const error_code& ec) {
      if (!ec) send();
    });
  }

  void close() {
    closed = true;
    error_code ignored;
    silence.cancel();
    reply_timer.cancel();
    retry.cancel();
    port.close(ignored);
  }
};

ModbusRtuServer::ModbusRtuServer(asio::io_context& io, const std::string& device,
                                 const modbus::SerialFormat& format, UnitMap units, ClockFn clock,
                                 std::function<void(const std::string&)> log)
    : impl_(std::make_shared<Impl>(io, device, format, std::move(units), std::move(clock),
                                   std::move(log))) {
  impl_->read();
}

ModbusRtuServer::~ModbusRtuServer() {
  auto impl = impl_;
  asio::post(impl->io, [impl] { impl->close(); });
}

void ModbusRtuServer::close() {
  auto impl = impl_;
  asio::post(impl->io, [impl] { impl->close(); });
}

ServerStats ModbusRtuServer::stats() const {
  std::lock_guard lk(impl_->mu);
  return impl_->stats;
}

// ---- ticker -----------------------------------------------------------------------------

struct ModelTicker::Impl : std::enable_shared_from_this<ModelTicker::Impl> {
  asio::steady_timer timer;
  UnitMap units;
  std::chrono::microseconds period;
  ClockFn clock;
  bool stopped = false;
  Impl(asio::io_context& io, UnitMap u, std::chrono::microseconds p, ClockFn c)
      : timer(io),
        units(std::move(u)),
        period(p),
        clock(c ? std::move(c) : ClockFn(default_clock)) {}
  void tick() {
    auto self = shared_from_this();
    timer.expires_after(period);
    timer.async_wait([self](const error_code& ec) {
      if (ec || self->stopped) return;
      const double t = self->clock();
      for (const auto& [unit, m] : self->units) m->advance(t);
      self->tick();
    });
  }
};

ModelTicker::ModelTicker(asio::io_context& io, UnitMap units, std::chrono::microseconds period,
                         ClockFn clock)
    : impl_(std::make_shared<Impl>(io, std::move(units), period, std::move(clock))) {
  impl_->tick();
}

ModelTicker::~ModelTicker() {
  stop();
}

void ModelTicker::stop() {
  auto impl = impl_;
  asio::post(impl->timer.get_executor(), [impl] {
    impl->stopped = true;
    impl->timer.cancel();
  });
}

}  // namespace dualcrane::drivers
