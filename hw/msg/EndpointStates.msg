string[] names
EndpointState[] states
