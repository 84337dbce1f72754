#!/usr/bin/env python3
"""CAM integration example: ball-end milling forces from a sphcut server.

    python3 client/python/cam_forces_example.py --server 127.0.0.1:50051 \
        --stubs build/client/python/gen --material AA7075-T6 --edge-radius-um 20 \
        --diameter-mm 8 --flutes 2 --helix-deg 30 --feed-per-tooth-mm 0.15 \
        --axial-depth-mm 2 --slope-deg 15

Steps: (1) connect; (2) ask for forces from the cached coefficients of (material, edge); if
none are cached, the server starts a characterisation job and we follow it to the end, then
ask again; (3) print the per-revolution summary and the force history (CSV with --csv).
Stubs come from `python3 -m grpc_tools.protoc` at build time (target sphcut_python_stubs).
"""
import argparse
import sys


def parse_args(argv):
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--server", default="127.0.0.1:50051")
    p.add_argument("--stubs", required=True, help="folder with the generated sphcut/v1/*_pb2*.py")
    p.add_argument("--material", default="AA7075-T6")
    p.add_argument("--rake-deg", type=float, default=0.0)
    p.add_argument("--edge-radius-um", type=float, default=20.0)
    p.add_argument("--diameter-mm", type=float, default=8.0)
    p.add_argument("--flutes", type=int, default=2)
    p.add_argument("--helix-deg", type=float, default=30.0)
    p.add_argument("--feed-per-tooth-mm", type=float, default=0.15)
    p.add_argument("--axial-depth-mm", type=float, default=2.0)
    p.add_argument("--slope-deg", type=float, default=15.0)
    p.add_argument("--spindle-rpm", type=float, default=10000.0)
    p.add_argument("--feeds-um", default="50,200,250", help="feeds of the characterisation if one is needed")
    p.add_argument("--csv", action="store_true", help="also print angle,fx,fy,fz,torque,power rows")
    return p.parse_args(argv)


def predict(args, milling_pb2, jobs_pb2):
    """The PredictForces request for the cut described by args."""
    req = milling_pb2.PredictForcesRequest(
        material_name=args.material,
        cutter=milling_pb2.Cutter(type="ball", diameter_mm=args.diameter_mm, flutes=args.flutes,
                                  helix_deg=args.helix_deg),
        feed_per_tooth_mm=args.feed_per_tooth_mm, axial_depth_mm=args.axial_depth_mm,
        slope_deg=args.slope_deg, spindle_rpm=args.spindle_rpm, characterize_if_missing=True)
    req.edge.rake_deg = args.rake_deg
    req.edge.edge_radius_um = args.edge_radius_um
    req.characterize.feeds_um.extend(float(f) for f in args.feeds_um.split(","))
    return req


def main(argv=None):
    args = parse_args(argv if argv is not None else sys.argv[1:])
    sys.path.insert(0, args.stubs)
    import grpc
    from sphcut.v1 import jobs_pb2, jobs_pb2_grpc, milling_pb2, milling_pb2_grpc

    # 1. Connect.
    channel = grpc.insecure_channel(args.server)
    grpc.channel_ready_future(channel).result(timeout=10)
    milling = milling_pb2_grpc.MillingServiceStub(channel)
    jobs = jobs_pb2_grpc.JobServiceStub(channel)

    # 2. Forces; characterise first if the server has no coefficients for this material and edge.
    request = predict(args, milling_pb2, jobs_pb2)
    response = milling.PredictForces(request, timeout=30)
    if response.HasField("characterize_job"):
        name = response.characterize_job.name
        print(f"no coefficients cached: following {name}", file=sys.stderr)
        for job in jobs.WatchJob(jobs_pb2.WatchJobRequest(name=name)):
            print(f"  {job.progress * 100:5.1f}% {job.progress_note}", file=sys.stderr)
        if job.state != jobs_pb2.JOB_STATE_SUCCEEDED:
            print(f"characterisation ended {jobs_pb2.JobState.Name(job.state)}: {job.error.message}")
            return 1
        response = milling.PredictForces(request, timeout=30)

    # 3. Report.
    print(f"coefficients {response.coefficient_set}; model {response.elapsed_ms:.2f} ms; forces on the tool")
    for label, s in (("Fx N", response.fx), ("Fy N", response.fy), ("Fz N", response.fz),
                     ("T N m", response.torque), ("P W", response.power)):
        print(f"{label:6s} min {s.min:9.2f}  max {s.max:9.2f}  mean {s.mean:9.2f}")
    if args.csv:
        print("angle_deg,fx_n,fy_n,fz_n,torque_nm,power_w")
        for row in zip(response.angle_deg, response.fx_n, response.fy_n, response.fz_n,
                       response.torque_nm, response.power_w):
            print(",".join(f"{v:.6g}" for v in row))
    return 0


if __name__ == "__main__":
    sys.exit(main())
