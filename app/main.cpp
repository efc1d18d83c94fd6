// Temporary entry point while the CLI is built (replaced in this same change series).
int main() { return 0; }
