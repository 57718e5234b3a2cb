# One consensus estimate sent over one live link (sender -> receiver) in one consensus round.
# Topic: /etcc/pair/<a>__<b>/estimate (a < b alphabetically; both directions share the pair topic).
# A bag of these alone gives C: every message is one estimate that crossed a link. Round 0's
# estimate also acknowledges the receiver's LinkRequest of that step ("on, heard you").

std_msgs/Header header    # stamp: time of sending (sim time under /clock)
string sender             # robot name, e.g. tb3_1
string receiver           # robot name
uint32 step               # control step of the sender (0-based)
uint16 round              # consensus round within the step (0 .. dT/dt - 1)
float64[3] c              # the sender's estimate [Fx, Fy, T] / N before this round's update
uint16 n_assumed          # the N the sender divides by (its view of the team size)
# Proof of origin (docs/security.md): HMAC-SHA256 with the link's pair key over sender, receiver,
# step, round, c, n_assumed and key_epoch. key_epoch 0 and a zero mac: unsigned (a team run with
# auth:=none); a keyed receiver drops it.
uint32 key_epoch          # generation of the team key the mac was made with (etcc keys rotate)
uint8[32] mac
