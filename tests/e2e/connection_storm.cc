// connection_storm ENDPOINT CONNECTIONS ROUNDS: ROUNDS times, opens CONNECTIONS ZeroMQ DEALER
// connections to a master, sends a ListJobs request on each, waits (at most 10 s) for the
// replies and closes them all. Prints how many replies came back. Loopback load for the
// "memory is given back" test (memory_e2e_test.cc); bounded in every loop.
#include <chrono>
#include <cstdlib>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "shepherd/wire/wire.h"
#include "zmq.hpp"

int main(int argc, char** argv) {
  if (argc != 4) {
    std::cerr << "usage: connection_storm ENDPOINT CONNECTIONS ROUNDS\n";
    return 1;
  }
  const std::string endpoint = argv[1];
  const int connections = std::atoi(argv[2]);
  const int rounds = std::atoi(argv[3]);
  if (connections <= 0 || connections > 10000 || rounds <= 0 || rounds > 100) {
    std::cerr << "connection_storm: CONNECTIONS in 1..10000, ROUNDS in 1..100\n";
    return 1;
  }
  zmq::context_t context;
  context.set(zmq::ctxopt::max_sockets, connections + 16);
  shepherd::proto::Envelope request = shepherd::wire::NewEnvelope(1);
  request.mutable_list_jobs();
  const std::string frame = shepherd::wire::Encode(request);
  for (int round = 0; round < rounds; ++round) {
    std::vector<std::unique_ptr<zmq::socket_t>> sockets;
    sockets.reserve(connections);
    for (int i = 0; i < connections; ++i) {
      auto s = std::make_unique<zmq::socket_t>(context, zmq::socket_type::dealer);
      s->set(zmq::sockopt::linger, 0);
      s->connect(endpoint);
      s->send(zmq::buffer(frame), zmq::send_flags::dontwait);
      sockets.push_back(std::move(s));
    }
    std::vector<zmq::pollitem_t> items;
    for (auto& s : sockets) items.push_back({s->handle(), 0, ZMQ_POLLIN, 0});
    std::vector<bool> answered(sockets.size(), false);
    int replies = 0;
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(10);
    while (replies < connections && std::chrono::steady_clock::now() < deadline) {
      zmq::poll(items, std::chrono::milliseconds(100));
      for (std::size_t i = 0; i < items.size(); ++i) {
        if (answered[i] || !(items[i].revents & ZMQ_POLLIN)) continue;
        zmq::message_t reply;
        while (sockets[i]->recv(reply, zmq::recv_flags::dontwait)) {
        }
        answered[i] = true;
        items[i].events = 0;
        ++replies;
      }
    }
    std::cout << "round " << round + 1 << ": " << replies << " of " << connections
              << " answered\n";
  }
  return 0;
}
