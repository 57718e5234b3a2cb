# Handshake for one undirected link, sent once per control period by each end that has the other
# among its K nearest. gamma_ij <- 1 if either end asks (paper Eq. 7): a link is live for step
# `step` when both ends have seen a request with on=true from either side, and each end has
# acknowledged (ack=true) the other's request for that step.
# Topic: /etcc/pair/<a>__<b>/request (a < b alphabetically).

std_msgs/Header header
string sender
string receiver
uint32 step
bool on                   # the sender's own trigger decision alpha >= 0 (or scheme rule)
bool ack                  # the sender has received the receiver's request for this step
