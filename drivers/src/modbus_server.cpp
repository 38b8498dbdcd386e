// SPDX-License-Identifier: GPL-3.0-or-later
#include "dualcrane/drivers/modbus_server.hpp"

#include <boost/asio/ip/tcp.hpp>
#include <boost/asio/post.hpp>
#include <boost/asio/read.hpp>
#include <boost/asio/serial_port.hpp>
#include <boost/asio/steady_timer.hpp>
#include <boost/asio/write.hpp>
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

struct ModbusTcpServer::Impl : std::enable_shared_from_this<ModbusTcpServer::Impl> {
  struct Session : std::enable_shared_from_this<Session> {
    std::shared_ptr<Impl> server;
    tcp::socket socket;
    asio::steady_timer delay;
    std::array<std::uint8_t, modbus::kMbapSize> header{};
    modbus::Bytes body;
    std::string peer;                     // "127.0.0.1:40312", for the ownership messages
    std::set<std::uint8_t> refusal_told;  // units whose refused write was already reported
    Session(std::shared_ptr<Impl> s, tcp::socket sock)
        : server(std::move(s)), socket(std::move(sock)), delay(socket.get_executor()) {
      error_code ec;
      const auto ep = socket.remote_endpoint(ec);
      peer =
          ec ? std::string("a client") : ep.address().to_string() + ":" + std::to_string(ep.port());
    }
    ~Session() { server->release(this); }

    void read() {
      auto self = shared_from_this();
      asio::async_read(socket, asio::buffer(header), [self](const error_code& ec, std::size_t) {
        if (ec) return self->stop();
        modbus::MbapHeader h;
        try {
          h = modbus::parse_mbap(self->header);
        } catch (const modbus::FrameError&) {
          return self->stop();  // not Modbus: hang up, as the spec allows
        }
        self->body.resize(h.length - 1u);
        asio::async_read(self->socket, asio::buffer(self->body),
                         [self, h](const error_code& ec2, std::size_t) {
                           if (ec2) return self->stop();
                           self->handle(h);
                         });
      });
    }
    void handle(const modbus::MbapHeader& h) {
      const double t = server->clock();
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
        asio::async_write(self->socket, asio::buffer(*frame),
                          [self, frame](const error_code& ec, std::size_t) {
                            if (ec) return self->stop();
                            self->read();
                          });
      };
      if (o.delay_s <= 0) return send();
      delay.expires_after(std::chrono::nanoseconds(static_cast<long long>(o.delay_s * 1e9)));
      delay.async_wait([send](const error_code& ec) {
        if (!ec) send();
      });
    }
    void stop() {
      error_code ignored;
      socket.shutdown(tcp::socket::shutdown_both, ignored);
      socket.close(ignored);
      delay.cancel();
      server->release(this);
    }
  };

  asio::io_context& io;
  tcp::acceptor acceptor;
  UnitMap units;
  ClockFn clock;
  TcpServerOptions options;
  std::mutex mu;
  ServerStats stats;
  bool closed = false;
  std::list<std::weak_ptr<Session>> sessions;
  // Single master: the connection that owns each unit's writes (io thread only).
  std::map<std::uint8_t, const Session*> owners;

  Impl(asio::io_context& ctx, const tcp::endpoint& ep, UnitMap u, ClockFn c, TcpServerOptions o)
      : io(ctx),
        acceptor(ctx),
        units(std::move(u)),
        clock(c ? std::move(c) : ClockFn(default_clock)),
        options(std::move(o)) {
    acceptor.open(ep.protocol());
    acceptor.set_option(tcp::acceptor::reuse_address(true));
    acceptor.bind(ep);
    acceptor.listen();
  }

  void accept() {
    auto self = shared_from_this();
    acceptor.async_accept([self](const error_code& ec, tcp::socket sock) {
      if (ec || self->closed) return;
      if (self->all_dropped()) {
        error_code ignored;
        sock.close(ignored);
      } else {
        error_code ignored;
        sock.set_option(tcp::no_delay(true), ignored);
        {
          std::lock_guard lk(self->mu);
          ++self->stats.connections;
        }
        auto s = std::make_shared<Session>(self, std::move(sock));
        self->sessions.remove_if([](const std::weak_ptr<Session>& w) { return w.expired(); });
        self->sessions.push_back(s);
        s->read();
      }
      self->accept();
    });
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
  modbus::SerialFormat format;
  UnitMap units;
  ClockFn clock;
  std::mutex mu;
  ServerStats stats;
  std::array<std::uint8_t, 256> buf{};
  modbus::Bytes rx;
  bool closed = false;

  Impl(asio::io_context& ctx, const std::string& device, const modbus::SerialFormat& f, UnitMap u,
       ClockFn c)
      : io(ctx),
        port(ctx),
        silence(ctx),
        reply_timer(ctx),
        format(f),
        units(std::move(u)),
        clock(c ? std::move(c) : ClockFn(default_clock)) {
    detail::open_serial(port, device, format);
  }

  void read() {
    auto self = shared_from_this();
    port.async_read_some(asio::buffer(buf), [self](const error_code& ec, std::size_t n) {
      if (ec || self->closed) return;
      self->rx.insert(self->rx.end(), self->buf.begin(),
                      self->buf.begin() + static_cast<std::ptrdiff_t>(n));
      self->frames();
      self->read();
    });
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
    port.close(ignored);
  }
};

ModbusRtuServer::ModbusRtuServer(asio::io_context& io, const std::string& device,
                                 const modbus::SerialFormat& format, UnitMap units, ClockFn clock)
    : impl_(std::make_shared<Impl>(io, device, format, std::move(units), std::move(clock))) {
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
