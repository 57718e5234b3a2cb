# Handshake for one undirected link, sent once per control period by each end that has the other
# among its K nearest. gamma_ij <- 1 if either end asks (paper Eq. 7): a link is live for step
# `step` when both ends have seen a request with on=true from either side, and each end has
# acknowledged (ack=true) the other's request for that step. Where the scheme runs consensus
# rounds, the acknowledgement "on=true, ack=true" is sent as that step's round-0 Estimate instead
# of a second request (docs/ros_graph.md, "The ack rides on round 0"); a request with ack=true is
# then "off, heard you" or "closed, off" (on=false). Receivers accept either form.
# Topic: /etcc/pair/<a>__<b>/request (a < b alphabetically).

std_msgs/Header header
string sender
string receiver
uint32 step
bool on                   # the sender's own trigger decision alpha >= 0 (or scheme rule)
bool ack                  # the sender has received the receiver's request for this step
# Proof of origin (docs/security.md): HMAC-SHA256 with the link's pair key over sender, receiver,
# step, seq, on, ack and key_epoch. seq only grows per (sender, receiver), so a replayed request
# (an older one of the same step) is refused.
uint32 seq                # the sender's request counter towards this receiver
uint32 key_epoch          # generation of the team key (0: unsigned, auth:=none)
uint8[32] mac
