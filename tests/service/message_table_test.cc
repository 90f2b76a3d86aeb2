// The protocol's table of senders (wire.h) and the master's routes agree: every message a
// peer may send is routed, no message only the master sends is.
#include "gtest/gtest.h"
#include "shepherd/service/wire.h"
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
    const bool from_peer = SenderToMaster(message) != Sender::kNoPeer;
    EXPECT_EQ(MessageRouter::Routes(message), from_peer) << body->field(i)->name();
    routed += from_peer;
  }
  EXPECT_EQ(routed, 14);
  EXPECT_FALSE(MessageRouter::Routes(proto::Envelope::BODY_NOT_SET));
}

TEST(MessageTableTest, SendersOfTheWorkerAndClientMessages) {
  EXPECT_EQ(SenderToMaster(proto::Envelope::kHello), Sender::kWorker);
  EXPECT_EQ(SenderToMaster(proto::Envelope::kResultBatch), Sender::kWorker);
  EXPECT_EQ(SenderToMaster(proto::Envelope::kHeartbeat), Sender::kWorker);
  EXPECT_EQ(SenderToMaster(proto::Envelope::kSubmitJob), Sender::kClient);
  EXPECT_EQ(SenderToMaster(proto::Envelope::kCancelJob), Sender::kClient);
  EXPECT_EQ(SenderToMaster(proto::Envelope::kGoodbye), Sender::kAnyPeer);
  EXPECT_EQ(SenderToMaster(proto::Envelope::kGetMasterInfo), Sender::kAnyPeer);
  EXPECT_EQ(SenderToMaster(proto::Envelope::kEvaluationBatch), Sender::kNoPeer);
  EXPECT_EQ(SenderToMaster(proto::Envelope::kJobStatus), Sender::kNoPeer);
}

}  // namespace
}  // namespace shepherd::service
