// Host of the precompiled header shared by all programs of the project.
int main() { return 0; }
