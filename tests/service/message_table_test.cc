// The protocol's table of senders (wire.h) and the master's routes agree: every message a
// peer may send is routed, no message only the master sends is.
#include "gtest/gtest.h"
#include "shepherd/wire/wire.h"
#include "src/message_router.h"

namespace shepherd::service {
namespace {

TEST(MessageTableTest, EveryMessageAPeerMaySendIsRoutedAndNoOther) {
  const google::protobuf::OneofDescriptor* body =
      proto::Envelope::descriptor()->FindOneofByName("body");
  ASSERT_NE(body, nullptr);
  int routed = 0;
  for (int i = 0; i < body->field_count(); ++i) {
    const auto message = static_cast<proto::Envelope::BodyCase>(body->field(i)->number());
    const bool from_peer = wire::SenderToMaster(message) != wire::Sender::kNoPeer;
    EXPECT_EQ(MessageRouter::Routes(message), from_peer) << body->field(i)->name();
    routed += from_peer;
  }
  EXPECT_EQ(routed, 14);
  EXPECT_FALSE(MessageRouter::Routes(proto::Envelope::BODY_NOT_SET));
}

TEST(MessageTableTest, SendersOfTheWorkerAndClientMessages) {
  EXPECT_EQ(wire::SenderToMaster(proto::Envelope::kHello), wire::Sender::kWorker);
  EXPECT_EQ(wire::SenderToMaster(proto::Envelope::kResultBatch), wire::Sender::kWorker);
  EXPECT_EQ(wire::SenderToMaster(proto::Envelope::kHeartbeat), wire::Sender::kWorker);
  EXPECT_EQ(wire::SenderToMaster(proto::Envelope::kSubmitJob), wire::Sender::kClient);
  EXPECT_EQ(wire::SenderToMaster(proto::Envelope::kCancelJob), wire::Sender::kClient);
  EXPECT_EQ(wire::SenderToMaster(proto::Envelope::kGoodbye), wire::Sender::kAnyPeer);
  EXPECT_EQ(wire::SenderToMaster(proto::Envelope::kGetMasterInfo), wire::Sender::kAnyPeer);
  EXPECT_EQ(wire::SenderToMaster(proto::Envelope::kEvaluationBatch), wire::Sender::kNoPeer);
  EXPECT_EQ(wire::SenderToMaster(proto::Envelope::kJobStatus), wire::Sender::kNoPeer);
}

}  // namespace
}  // namespace shepherd::service
