// Benchmark: straightest-geodesic face crossings per second on a 160k-triangle torus.
int main() { return 0; }
