"""Time-domain simulator of the STM Z loop and simulated swept-sine campaigns (SPEC §6)."""
